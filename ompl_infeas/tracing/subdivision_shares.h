#ifndef OMPL_INFEAS_TRACING_SUBDIVISION_SHARES_H
#define OMPL_INFEAS_TRACING_SUBDIVISION_SHARES_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/tracing/batch_triangulation.h"

namespace ompl_infeas::tracing
{
    /// \brief One share of batch triangulation's fine stage: BatchOptions::subdivideBatch and
    /// BatchOptions::uncoveredBatch of one worker (a GPU's cuda::DeviceSubdivider, for the
    /// multi-GPU backend).
    struct SubdivisionShare
    {
        SubdivideBatchFunction subdivide;
        UncoveredBatchFunction uncovered;
    };

    /// \brief Spreads each call of batch triangulation's fine stage over several shares, each on
    /// its own host thread, and joins their answers as one worker's.
    ///
    /// A batch of coarse simplices is cut into contiguous, nearly equal runs, share i taking the
    /// i-th. Each share returns its run's crossings in the CPU's order (by simplex, then by
    /// template edge), so their concatenation in share order is the order of one call over the
    /// whole batch: the edges, points, bounds flags and fused-check verdicts are those of one
    /// share. The closure test is split the same way over the edges; its answer is a set (repeats
    /// and order do not matter), so the concatenation is again one call's.
    ///
    /// Every share runs to its end before a call returns; when some throw, the lowest share's
    /// exception reaches the caller (the others are dropped), so nothing is left running.
    class SubdivisionShares
    {
    public:
        /// \brief \e dimension: N, the values per base and per order. Throws
        /// std::invalid_argument for no shares, a share without both functions, or N < 1.
        SubdivisionShares(std::vector<SubdivisionShare> shares, int dimension);

        /// \brief BatchOptions::subdivideBatch over all shares.
        void subdivide(const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                       FineCrossingBatch &out);
        /// \brief BatchOptions::uncoveredBatch over all shares.
        void uncovered(const coxeter::EdgeKey *edges, std::size_t count, const std::int32_t *processedBases,
                       const std::uint8_t *processedOrders, std::size_t processedCount,
                       std::vector<std::int32_t> &bases, std::vector<std::uint8_t> &orders);

        std::size_t size() const
        {
            return shares_.size();
        }

    private:
        std::vector<SubdivisionShare> shares_;
        std::size_t dimension_;
    };

    /// \brief The first item of share \e share when \e count items are cut into \e shares
    /// contiguous runs whose lengths differ by one at most (share == shares gives count).
    std::size_t shareBegin(std::size_t count, std::size_t shares, std::size_t share);
}  // namespace ompl_infeas::tracing

#endif
