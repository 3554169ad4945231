#ifndef OMPL_INFEAS_LEARNING_KERNEL_ROW_CACHE_H
#define OMPL_INFEAS_LEARNING_KERNEL_ROW_CACHE_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace ompl_infeas::learning
{
    /// \brief Rows K(s, .) of an RBF kernel matrix over fixed points, computed on demand and
    /// kept in a fixed number of float slots; the least recently used row is evicted.
    ///
    /// Only the entries of the \e active columns are computed (the solver's shrunk variable
    /// set); a row stays valid while the caller passes the same \e generation, which the caller
    /// changes whenever the active set grows. The two most recently returned rows stay valid
    /// until the next call (the solver needs the rows of both working-set variables at once),
    /// which is why at least two slots exist.
    class KernelRowCache
    {
    public:
        /// \brief \e points is row-major, \e count rows of \e dimension values; it must outlive
        /// the cache.
        KernelRowCache(const double *points, std::size_t count, int dimension, double gamma, double megabytes);

        /// \brief K(s, t) as the rows hold it (rounded to float), computed afresh.
        float value(std::size_t s, std::size_t t) const;

        /// \brief K(s, t), valid for every t in \e active.
        const float *row(std::size_t s, const std::vector<std::size_t> &active, std::uint64_t generation);

        std::size_t slots() const
        {
            return slots_.size();
        }
        std::size_t misses() const
        {
            return misses_;
        }

    private:
        void compute(std::size_t s, const std::vector<std::size_t> &active, float *out) const;

        const double *points_;
        std::size_t count_;
        int dimension_;
        double gamma_;
        std::size_t maxSlots_;
        std::vector<std::unique_ptr<float[]>> slots_;
        std::vector<std::int64_t> rowSlot_;   // -1: not cached
        std::vector<std::int64_t> slotRow_;   // -1: empty
        std::vector<std::uint64_t> lastUse_;     // per slot
        std::vector<std::uint64_t> generation_;  // per slot: the active set it was computed for
        std::uint64_t clock_{0};
        std::size_t misses_{0};
    };
}  // namespace ompl_infeas::learning

#endif
