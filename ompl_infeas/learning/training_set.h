#ifndef OMPL_INFEAS_LEARNING_TRAINING_SET_H
#define OMPL_INFEAS_LEARNING_TRAINING_SET_H

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace ompl_infeas::learning
{
    /// \brief The rows the SVM trains on, in unit-cube coordinates, and the scale of the gap
    /// between the classes.
    struct TrainingSet
    {
        Eigen::MatrixXd inner;
        Eigen::MatrixXd outer;
        /// \brief Median over the inner rows of the distance to the nearest outer row among the
        /// first \e gapRows outer configurations (see selectTrainingSet).
        double medianGap{0.0};
    };

    /// \brief Caps on the training set (libsvm's cost grows with the square of the rows).
    struct TrainingCaps
    {
        std::size_t inner{3000};
        std::size_t outer{8000};
        /// \brief Thin a class over its cap by keeping its rows nearest the other class (all of
        /// whose rows count), and \e farShare of the cap evenly spread over the rest, instead of
        /// thinning evenly. Meant for medially labelled classes (NearestFreeClass), whose rows near
        /// the boundary all lie in the obstacle band.
        bool nearestFirst{false};
        double farShare{0.1};
        /// \brief Thin the inner class alone nearest-first (its rows nearest the outer class,
        /// then \e innerFarShare of its cap spread evenly over the rest); the outer class stays
        /// evenly thinned unless nearestFirst. The free manifold points a cycle returns lie at
        /// the surface that missed them, next to its colliding points: evenly thinned, a class
        /// ten times its cap trains on a tenth of them, and the next surface misses the rest
        /// again (docs/planner.md, "The training rows").
        bool innerBoundaryFirst{false};
        double innerFarShare{0.3};
    };

    /// \brief Every stride-th index of [0, count), at most \e cap of them, spread over the whole
    /// range (the thinning used for training rows and seed starts).
    std::vector<std::size_t> evenlySpaced(std::size_t count, std::size_t cap);

    /// \brief Maps configurations into the unit cube of the bounds [lower, lower + width] and
    /// picks the training rows: both classes thinned evenly (deterministic). Keeping the outer
    /// samples nearest the inner class instead was tried and made the surface hug free space
    /// (the 2-D room scene needed 26 cycles and no proof instead of 7 cycles and a proof).
    ///
    /// The gap is measured against the first \e gapRows outer configurations only (all when
    /// larger than the outer class): the planner puts its sampled configurations first and the
    /// colliding manifold points last, because those lie one simplex from the free manifold
    /// points of the inner class and would shrink the gap to the lattice scale.
    TrainingSet selectTrainingSet(const std::vector<std::vector<double>> &inner,
                                  const std::vector<std::vector<double>> &outer, const Eigen::VectorXd &lower,
                                  const Eigen::VectorXd &width, const TrainingCaps &caps = {},
                                  std::size_t gapRows = static_cast<std::size_t>(-1));

    /// \brief Appends \e row to \e rows unless an identical row is there already.
    void keepRow(Eigen::MatrixXd &rows, const Eigen::VectorXd &row);

}  // namespace ompl_infeas::learning

#endif
