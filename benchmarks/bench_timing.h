// Wall-clock timing shared by the benchmarks: the median of repeated runs after a warm-up.
#ifndef OMPL_INFEAS_BENCHMARKS_BENCH_TIMING_H
#define OMPL_INFEAS_BENCHMARKS_BENCH_TIMING_H

#include <algorithm>
#include <chrono>
#include <vector>

namespace bench_timing
{
    /// Seconds of the median of \e repeats runs of \e f, after one warm-up run.
    template <class F>
    double medianSeconds(int repeats, F &&f)
    {
        std::vector<double> t;
        for (int r = 0; r < repeats + 1; ++r)
        {
            const auto start = std::chrono::steady_clock::now();
            f();
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            if (r > 0)
                t.push_back(s);
        }
        std::sort(t.begin(), t.end());
        return t[t.size() / 2];
    }
}  // namespace bench_timing

#endif
