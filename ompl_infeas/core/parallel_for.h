#ifndef OMPL_INFEAS_CORE_PARALLEL_FOR_H
#define OMPL_INFEAS_CORE_PARALLEL_FOR_H

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace ompl_infeas
{
    /// \brief The thread count to use for \e requested (0 = all hardware threads), at least 1.
    inline unsigned resolveThreadCount(unsigned requested)
    {
        if (requested > 0)
            return requested;
        return std::max(1u, std::thread::hardware_concurrency());
    }

    /// \brief Splits [0, count) into contiguous slices, at most one per thread and each of at least
    /// \e grain items (starting threads costs more than small slices save), and runs
    /// body(begin, end, slice) on each, the calling thread taking slice 0. Slices depend only on
    /// count, threads and grain, so per-slice outputs concatenated in slice order are
    /// deterministic. The first exception thrown by a slice is rethrown after all have finished.
    template <class Body>
    void parallelFor(std::size_t count, unsigned threads, Body &&body, std::size_t grain = 256)
    {
        const std::size_t bySize = std::max<std::size_t>(1, count / std::max<std::size_t>(1, grain));
        const std::size_t slices = std::max<std::size_t>(1, std::min<std::size_t>({threads, count, bySize}));
        if (slices == 1)
        {
            body(std::size_t{0}, count, std::size_t{0});
            return;
        }
        std::vector<std::exception_ptr> errors(slices);
        auto run = [&](std::size_t s) {
            try
            {
                body(count * s / slices, count * (s + 1) / slices, s);
            }
            catch (...)
            {
                errors[s] = std::current_exception();
            }
        };
        std::vector<std::thread> workers;
        workers.reserve(slices - 1);
        for (std::size_t s = 1; s < slices; ++s)
            workers.emplace_back(run, s);
        run(0);
        for (std::thread &w : workers)
            w.join();
        for (const std::exception_ptr &e : errors)
            if (e)
                std::rethrow_exception(e);
    }
}  // namespace ompl_infeas

#endif
