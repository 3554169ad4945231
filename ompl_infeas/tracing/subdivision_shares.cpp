#include "ompl_infeas/tracing/subdivision_shares.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "ompl_infeas/core/parallel_for.h"

namespace ompl_infeas::tracing
{
    namespace
    {
        // Runs work(i, begin, end) for every share i with items [begin, end) of \e count, one
        // thread per share (parallelFor's slices, one share each: share 0 on the calling thread,
        // the lowest share's exception rethrown once all have ended).
        template <typename Work>
        void runShares(std::size_t shares, std::size_t count, Work work)
        {
            parallelFor(
                shares, static_cast<unsigned>(shares),
                [&](std::size_t first, std::size_t last, std::size_t) {
                    for (std::size_t i = first; i < last; ++i)
                    {
                        const std::size_t begin = shareBegin(count, shares, i), end = shareBegin(count, shares, i + 1);
                        if (end > begin)
                            work(i, begin, end);
                    }
                },
                1);
        }

        template <typename T>
        void append(std::vector<T> &to, const std::vector<T> &from)
        {
            to.insert(to.end(), from.begin(), from.end());
        }
    }  // namespace

    std::size_t shareBegin(std::size_t count, std::size_t shares, std::size_t share)
    {
        // count * share / shares without overflow for any count a batch can have.
        return count / shares * share + count % shares * share / shares;
    }

    SubdivisionShares::SubdivisionShares(std::vector<SubdivisionShare> shares, int dimension)
      : shares_(std::move(shares)), dimension_(dimension > 0 ? static_cast<std::size_t>(dimension) : 0)
    {
        if (shares_.empty())
            throw std::invalid_argument("SubdivisionShares: no shares; expected at least one");
        if (dimension < 1)
            throw std::invalid_argument("SubdivisionShares: dimension " + std::to_string(dimension) +
                                        "; expected at least 1");
        for (std::size_t i = 0; i < shares_.size(); ++i)
            if (!shares_[i].subdivide || !shares_[i].uncovered)
                throw std::invalid_argument("SubdivisionShares: share " + std::to_string(i) +
                                            " lacks its subdivide or uncovered function");
    }

    void SubdivisionShares::subdivide(const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                                      FineCrossingBatch &out)
    {
        const std::size_t n = shares_.size();
        std::vector<FineCrossingBatch> parts(n);
        runShares(n, count, [&](std::size_t i, std::size_t begin, std::size_t end) {
            shares_[i].subdivide(bases + begin * dimension_, orders + begin * dimension_, end - begin, parts[i]);
        });
        out = FineCrossingBatch{};
        // Verdicts come back only if every share with crossings checked them: a share without
        // them would leave the joined list out of step with the crossings.
        bool checked = true;
        for (const FineCrossingBatch &part : parts)
            checked = checked && part.collides.size() == part.keys.size();
        for (const FineCrossingBatch &part : parts)
        {
            append(out.keys, part.keys);
            append(out.points, part.points);
            append(out.flags, part.flags);
            if (checked)
                append(out.collides, part.collides);
            out.evaluations += part.evaluations;
        }
    }

    void SubdivisionShares::uncovered(const coxeter::EdgeKey *edges, std::size_t count,
                                      const std::int32_t *processedBases, const std::uint8_t *processedOrders,
                                      std::size_t processedCount, std::vector<std::int32_t> &bases,
                                      std::vector<std::uint8_t> &orders)
    {
        const std::size_t n = shares_.size();
        std::vector<std::vector<std::int32_t>> partBases(n);
        std::vector<std::vector<std::uint8_t>> partOrders(n);
        runShares(n, count, [&](std::size_t i, std::size_t begin, std::size_t end) {
            shares_[i].uncovered(edges + begin, end - begin, processedBases, processedOrders, processedCount,
                                 partBases[i], partOrders[i]);
        });
        bases.clear();
        orders.clear();
        for (std::size_t i = 0; i < n; ++i)
        {
            append(bases, partBases[i]);
            append(orders, partOrders[i]);
        }
    }
}  // namespace ompl_infeas::tracing
