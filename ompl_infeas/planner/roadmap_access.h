#ifndef OMPL_INFEAS_PLANNER_ROADMAP_ACCESS_H
#define OMPL_INFEAS_PLANNER_ROADMAP_ACCESS_H

// Internal to InfeasibilityPRM: OMPL's PRM with access to its components and milestones, and a
// validity checker that keeps the invalid states PRM would otherwise throw away.

#include <mutex>
#include <vector>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/prm/PRM.h>

#include "ompl_infeas/planner/milestone_placement.h"

namespace ompl_infeas::detail
{
    /// Delegates to the user's checker and records the states it rejects (up to a cap, then
    /// replacing old ones in turn, so the record follows the roadmap's growth).
    class RecordingValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        RecordingValidityChecker(const ompl::base::SpaceInformationPtr &si, ompl::base::StateValidityCheckerPtr inner,
                                 unsigned dimension, std::size_t cap = 20000)
          : ompl::base::StateValidityChecker(si), inner_(std::move(inner)), dimension_(dimension), cap_(cap)
        {
        }

        bool isValid(const ompl::base::State *state) const override
        {
            const bool valid = inner_->isValid(state);
            if (!valid)
            {
                const double *v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                std::lock_guard<std::mutex> lock(mutex_);
                if (invalid_.size() < cap_)
                    invalid_.emplace_back(v, v + dimension_);
                else
                    invalid_[next_++ % cap_].assign(v, v + dimension_);
            }
            return valid;
        }

        std::vector<std::vector<double>> invalidStates() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return invalid_;
        }

        void clear()
        {
            std::lock_guard<std::mutex> lock(mutex_);
            invalid_.clear();
            next_ = 0;
        }

    private:
        ompl::base::StateValidityCheckerPtr inner_;
        unsigned dimension_;
        std::size_t cap_;
        mutable std::mutex mutex_;
        mutable std::vector<std::vector<double>> invalid_;
        mutable std::size_t next_{0};
    };

    /// PRM's protected members, used between (never during) PRM::solve calls on the solve thread.
    class RoadmapPRM : public ompl::geometric::PRM
    {
    public:
        using ompl::geometric::PRM::PRM;

        /// Milestones (free states) of the start's component, the goal's, and the rest.
        void components(std::vector<std::vector<double>> &start, std::vector<std::vector<double>> &goal,
                        std::vector<std::vector<double>> &rest)
        {
            const unsigned n = si_->getStateDimension();
            if (startM_.empty() || goalM_.empty())
                return;
            const auto startSet = disjointSets_.find_set(startM_.front());
            const auto goalSet = disjointSets_.find_set(goalM_.front());
            for (const Vertex v : boost::make_iterator_range(boost::vertices(g_)))
            {
                const double *q = stateProperty_[v]->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                const auto set = disjointSets_.find_set(v);
                (set == startSet ? start : set == goalSet ? goal : rest).emplace_back(q, q + n);
            }
        }

        /// Adds a free state (copied) as a milestone, connecting it as PRM does.
        Vertex addFreeMilestone(const ompl::base::State *state)
        {
            return addMilestone(si_->cloneState(state));
        }

        /// Where milestones are now: in the start's component, the goal's, or another one.
        MilestonePlacement place(const std::vector<Vertex> &milestones)
        {
            MilestonePlacement p;
            if (startM_.empty() || goalM_.empty())
                return p;
            const auto startSet = disjointSets_.find_set(startM_.front());
            const auto goalSet = disjointSets_.find_set(goalM_.front());
            for (const Vertex v : milestones)
            {
                const auto set = disjointSets_.find_set(v);
                if (set == startSet)
                    ++p.start;
                else if (set == goalSet)
                    ++p.goal;
                else
                {
                    ++p.elsewhere;
                    if (boost::out_degree(v, g_) == 0)
                        ++p.unconnected;
                }
            }
            return p;
        }
    };
}  // namespace ompl_infeas::detail

#endif
