#ifndef OMPL_INFEAS_PLANNER_LEVEL_SEARCH_H
#define OMPL_INFEAS_PLANNER_LEVEL_SEARCH_H

/// \file
/// \brief Which level of the learned function to trace again after certification refused a
/// proof: the planner's retrace of one training at M = -s instead of M = 0.

#include <algorithm>
#include <cmath>
#include <vector>

namespace ompl_infeas::detail
{
    /// \brief Brackets the shift s of the traced level (the surface is M + s = 0 for the learned
    /// M) between one that left failures on the side they started on and one that went too far.
    ///
    /// Why: on the 6-DoF key every facet certification refused lay on the inner side of M = 0
    /// (M > 0 there, up to 0.33), and every one of them was a chord effect: the learned surface
    /// itself collides there, but the piecewise-linear facets between its lattice points cut
    /// into the free pocket it encloses (benchmarks/RESULTS.md, "Shifted levels"). Tracing a
    /// level a little outside moves the chords into the obstacle; too far and the surface meets
    /// the free space on the other side. Shifts are along one direction only, away from the
    /// first refusal's failures; failures on both sides end the search, and so does a bracket
    /// narrower than the failures were deep at its short end: the chords are about as deep at
    /// every nearby level, and a band between the two free spaces that is thinner than them
    /// cannot hold them (UR5 5-DoF ball, seed 4: failures 0.15 deep at M = 0, free vertices at
    /// M = -0.115, and the level between still refused; benchmarks/RESULTS.md, "Shifted levels").
    class LevelSearch
    {
    public:
        /// \brief \e step times the largest failure value is how far beyond them the next level
        /// goes (a chord's depth in M's units changes little between nearby levels).
        explicit LevelSearch(double step = 1.5) : step_(step)
        {
        }

        /// \brief Certification refused the proof traced at shift(); \e values are the traced
        /// function's values (M + shift()) at its failures (free facet points, centroids of
        /// pieces without a witness). Returns whether another level is worth tracing; if so,
        /// shift() is that level.
        bool refused(const std::vector<double> &values)
        {
            if (values.empty())
                return false;
            if (direction_ == 0)
            {
                direction_ = values.front() > 0.0 ? 1 : -1;
                if (!oneSide(values, direction_))
                    return false;
            }
            if (oneSide(values, direction_))
            {
                // Still short: the level goes further, but not past the midpoint of a known bracket.
                low_ = distance_;
                depthAtLow_ = largest(values);
                distance_ += step_ * depthAtLow_;
                if (high_ > 0.0)
                    distance_ = std::min(distance_, 0.5 * (low_ + high_));
                return true;
            }
            if (oneSide(values, -direction_))
                return tooFar();
            return false;
        }

        /// \brief The trace at shift() met free space at its vertices (a shifted level only):
        /// it went too far. Returns whether a level between it and the last short one is worth
        /// tracing.
        bool tooFar()
        {
            if (direction_ == 0)
                return false;
            high_ = distance_;
            if (high_ - low_ < depthAtLow_)
                return false;
            distance_ = 0.5 * (low_ + high_);
            return distance_ > low_;
        }

        /// \brief The bias to add to the learned function: the level to trace is M = -shift().
        double shift() const
        {
            return direction_ * distance_;
        }

    private:
        static bool oneSide(const std::vector<double> &values, int direction)
        {
            return std::all_of(values.begin(), values.end(), [direction](double v) { return direction * v > 0.0; });
        }

        static double largest(const std::vector<double> &values)
        {
            double m = 0.0;
            for (const double v : values)
                m = std::max(m, std::abs(v));
            return m;
        }

        double step_;
        int direction_{0};  // +1: failures where M > 0, so levels below 0 are traced; -1: above
        double distance_{0.0}, low_{0.0}, high_{0.0};
        double depthAtLow_{0.0};  // the deepest failure at low_
    };
}  // namespace ompl_infeas::detail

#endif
