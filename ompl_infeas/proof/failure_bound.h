#ifndef OMPL_INFEAS_PROOF_FAILURE_BOUND_H
#define OMPL_INFEAS_PROOF_FAILURE_BOUND_H

#include <atomic>
#include <cstddef>
#include <limits>
#include <mutex>
#include <queue>

namespace ompl_infeas::proof::detail
{
    /// \brief Where a certification that stops after \e most failed facets may stop: the edge
    /// of the most-th failure in edge order among those found so far (a facet counted at the
    /// edge that owns it). Edges beyond it need not be examined; every edge up to it must be.
    ///
    /// Why: workers take runs of edges in turn, so the first \e most failures found depend on
    /// the schedule, and with them the counts, the examples and the patches made from them
    /// (the CPU's run of a proof then only roughly predicts the device's). The first \e most in
    /// edge order are those one worker walking every edge would find, whatever the threads,
    /// the device and its speed.
    class FailureBound
    {
    public:
        /// \param most failures after which to stop (0: never).
        explicit FailureBound(std::size_t most) : most_(most)
        {
        }

        /// \brief \e count failed facets owned by \e edge.
        void add(std::size_t edge, std::size_t count)
        {
            if (most_ == 0 || count == 0)
                return;
            const std::lock_guard<std::mutex> lock(mutex_);
            for (std::size_t i = 0; i < count; ++i)
            {
                if (smallest_.size() < most_)
                    smallest_.push(edge);
                else if (edge < smallest_.top())
                {
                    smallest_.pop();
                    smallest_.push(edge);
                }
                else
                    break;
            }
            if (smallest_.size() == most_)
                edge_.store(smallest_.top());
        }

        /// \brief The last edge to examine: none() until \e most failures have been found, then
        /// only ever smaller.
        std::size_t edge() const
        {
            return edge_.load();
        }

        static constexpr std::size_t none()
        {
            return std::numeric_limits<std::size_t>::max();
        }

    private:
        const std::size_t most_;
        std::mutex mutex_;
        std::priority_queue<std::size_t> smallest_;  // the most smallest failure edges, largest on top
        std::atomic<std::size_t> edge_{none()};
    };
}  // namespace ompl_infeas::proof::detail

#endif
