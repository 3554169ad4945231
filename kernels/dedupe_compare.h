// The two ways the CUDA issue asks to compare for deduplicating packed edge keys on the device:
// our open-addressing hash set (the one DeviceTracer uses) and CUB's radix sort + unique.
// Internal to the CUDA backend; benchmarks/dedupe_bench calls it.
#ifndef OMPL_INFEAS_KERNELS_DEDUPE_COMPARE_H
#define OMPL_INFEAS_KERNELS_DEDUPE_COMPARE_H

#include <cstddef>
#include <vector>

#include "ompl_infeas/coxeter/edge_key.h"

namespace ompl_infeas::cuda::detail
{
    struct DedupeTiming
    {
        std::size_t distinctByHash{0}, distinctBySort{0};
        /// Kernel time (CUDA events) of each way, medians over the repeats, in milliseconds; the
        /// keys are on the device before and the distinct keys stay there after.
        double hashMilliseconds{0.0}, sortMilliseconds{0.0};
        /// The two ways found the same set of keys.
        bool sameSet{false};
    };

    /// Uploads \e keys once and deduplicates them \e repeats times each way (after one warm-up).
    /// Throws CudaError on any failure.
    DedupeTiming compareDedupe(const std::vector<coxeter::EdgeKey> &keys, int repeats);
}  // namespace ompl_infeas::cuda::detail

#endif
