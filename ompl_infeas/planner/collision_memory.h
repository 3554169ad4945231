#ifndef OMPL_INFEAS_PLANNER_COLLISION_MEMORY_H
#define OMPL_INFEAS_PLANNER_COLLISION_MEMORY_H
// Internal to InfeasibilityPRM: the colliding manifold points kept for the next trainings.

#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace ompl_infeas::detail
{
    /// The colliding manifold points kept for the next trainings, under one of two policies.
    /// "first" (the default): the first \e capacity offered are kept, later ones dropped; in
    /// tracing order that is one corner of the first surface, but on the generic 4-D shell it
    /// proved in 276 s where "recent" took much longer (docs/planner.md, "The training rows").
    /// "recent": each trace offers every point to a reservoir of \e perTrace (a uniform sample
    /// of the trace), and committing it replaces the oldest kept points beyond \e capacity, so
    /// the kept points are those of the last few surfaces.
    class CollisionMemory
    {
    public:
        enum class Policy
        {
            first,
            recent
        };

        CollisionMemory(std::size_t capacity, std::size_t perTrace, Policy policy = Policy::first)
          : capacity_(capacity), perTrace_(perTrace), policy_(policy)
        {
        }

        /// Clears, and keeps from now on under \e policy.
        void setPolicy(Policy policy)
        {
            clear();
            policy_ = policy;
        }
        Policy policy() const
        {
            return policy_;
        }

        /// Starts a trace's offers (dropping uncommitted ones), drawing from \e seed ("recent").
        void beginTrace(std::uint64_t seed)
        {
            reservoir_.clear();
            offered_ = 0;
            random_.seed(seed);
        }

        /// Offers one colliding configuration of the current trace (moved from when kept: the
        /// planner offers every colliding point of a trace, millions of them).
        void offer(std::vector<double> q)
        {
            ++offered_;
            if (policy_ == Policy::first)
            {
                if (kept_.size() + reservoir_.size() < capacity_)
                    reservoir_.push_back(std::move(q));
                return;
            }
            if (reservoir_.size() < perTrace_)
            {
                reservoir_.push_back(std::move(q));
                return;
            }
            const std::uint64_t slot = std::uniform_int_distribution<std::uint64_t>(0, offered_ - 1)(random_);
            if (slot < perTrace_)
                reservoir_[slot] = std::move(q);
        }

        /// Keeps the current trace's offers: all that fit ("first"), or its sample, replacing
        /// the oldest kept points beyond capacity ("recent").
        void commitTrace()
        {
            for (std::vector<double> &q : reservoir_)
            {
                if (kept_.size() < capacity_)
                    kept_.push_back(std::move(q));
                else
                    kept_[next_++ % capacity_] = std::move(q);
            }
            reservoir_.clear();
            offered_ = 0;
        }

        const std::vector<std::vector<double>> &kept() const
        {
            return kept_;
        }

        void clear()
        {
            kept_.clear();
            reservoir_.clear();
            offered_ = 0;
            next_ = 0;
        }

    private:
        std::size_t capacity_, perTrace_;
        Policy policy_;
        std::vector<std::vector<double>> kept_, reservoir_;
        std::uint64_t offered_{0};
        std::size_t next_{0};
        std::mt19937_64 random_;
    };
}  // namespace ompl_infeas::detail

#endif
