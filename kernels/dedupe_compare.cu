#include "dedupe_compare.h"

#include <algorithm>

#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_select.cuh>

#include "batched_launch.h"
#include "cuda_check.h"
#include "device_buffer.h"
#include "device_key_table.cuh"

namespace ompl_infeas::cuda::detail
{
    namespace
    {
        using Wide = unsigned __int128;  // hi, then lo: the keys' order

        __global__ void insertKernel(const coxeter::EdgeKey *keys, unsigned long long count, KeyTableView table,
                                     coxeter::EdgeKey *out, unsigned long long *outCount)
        {
            const unsigned long long i = static_cast<unsigned long long>(blockIdx.x) * blockDim.x + threadIdx.x;
            if (i >= count)
                return;
            bool inserted = false;
            tableInsert(table, keys[i], inserted);
            if (inserted)
                out[atomicAdd(outCount, 1ULL)] = keys[i];
        }

        __global__ void widenKernel(const coxeter::EdgeKey *keys, unsigned long long count, Wide *wide)
        {
            const unsigned long long i = static_cast<unsigned long long>(blockIdx.x) * blockDim.x + threadIdx.x;
            if (i < count)
                wide[i] = (static_cast<Wide>(keys[i].hi) << 64) | keys[i].lo;
        }

        double median(std::vector<double> v)
        {
            std::sort(v.begin(), v.end());
            return v[v.size() / 2];
        }
    }  // namespace

    DedupeTiming compareDedupe(const std::vector<coxeter::EdgeKey> &keys, int repeats)
    {
        const std::size_t n = keys.size();
        DedupeTiming timing;
        if (n == 0)
            return timing;
        DeviceBuffer<coxeter::EdgeKey> dKeys(n), distinct(n);
        dKeys.upload(keys.data(), n);
        DeviceBuffer<unsigned long long> counter(1);
        constexpr int block = 256;
        const auto grid = static_cast<unsigned>((n + block - 1) / block);

        // Hash: a table sized as DeviceTracer sizes its own (at most half full), then one insert
        // kernel whose inserting threads compact the new keys.
        KeyTableStorage<double> table;
        const unsigned long long slots = slotsFor(n, 1);
        std::vector<double> hashTimes, sortTimes;
        LaunchTimer timer;
        for (int r = 0; r <= repeats; ++r)
        {
            makeTable(table, slots, false);
            OMPL_INFEAS_CUDA_CHECK(cudaMemset(counter.data(), 0, sizeof(unsigned long long)));
            timer.start();
            insertKernel<<<grid, block>>>(dKeys.data(), n, table.view(), distinct.data(), counter.data());
            OMPL_INFEAS_CUDA_CHECK_LAUNCH("insertKernel");
            const double ms = timer.stop();
            if (r > 0)
                hashTimes.push_back(ms);
        }
        unsigned long long byHash = 0;
        counter.download(&byHash, 1);

        // Sort: widen to 128-bit integers, radix sort, unique.
        DeviceBuffer<Wide> wide(n), sorted(n), unique(n);
        DeviceBuffer<int> uniqueCount(1);
        std::size_t sortBytes = 0, uniqueBytes = 0;
        OMPL_INFEAS_CUDA_CHECK(cub::DeviceRadixSort::SortKeys(nullptr, sortBytes, wide.data(), sorted.data(),
                                                              static_cast<int>(n)));
        OMPL_INFEAS_CUDA_CHECK(cub::DeviceSelect::Unique(nullptr, uniqueBytes, sorted.data(), unique.data(),
                                                         uniqueCount.data(), static_cast<int>(n)));
        DeviceBuffer<unsigned char> scratch(std::max(sortBytes, uniqueBytes));
        for (int r = 0; r <= repeats; ++r)
        {
            timer.start();
            widenKernel<<<grid, block>>>(dKeys.data(), n, wide.data());
            OMPL_INFEAS_CUDA_CHECK_LAUNCH("widenKernel");
            std::size_t bytes = sortBytes;
            OMPL_INFEAS_CUDA_CHECK(cub::DeviceRadixSort::SortKeys(scratch.data(), bytes, wide.data(), sorted.data(),
                                                                  static_cast<int>(n)));
            bytes = uniqueBytes;
            OMPL_INFEAS_CUDA_CHECK(cub::DeviceSelect::Unique(scratch.data(), bytes, sorted.data(), unique.data(),
                                                             uniqueCount.data(), static_cast<int>(n)));
            const double ms = timer.stop();
            if (r > 0)
                sortTimes.push_back(ms);
        }
        int bySort = 0;
        uniqueCount.download(&bySort, 1);

        timing.distinctByHash = static_cast<std::size_t>(byHash);
        timing.distinctBySort = static_cast<std::size_t>(bySort);
        timing.hashMilliseconds = median(hashTimes);
        timing.sortMilliseconds = median(sortTimes);
        // The same set: the hash's keys, sorted on the host, against the sort's.
        std::vector<coxeter::EdgeKey> hashKeys(timing.distinctByHash);
        distinct.download(hashKeys.data(), hashKeys.size());
        std::sort(hashKeys.begin(), hashKeys.end());
        std::vector<Wide> sortKeys(timing.distinctBySort);
        unique.download(sortKeys.data(), sortKeys.size());
        timing.sameSet = hashKeys.size() == sortKeys.size();
        for (std::size_t i = 0; timing.sameSet && i < hashKeys.size(); ++i)
            timing.sameSet = sortKeys[i] == ((static_cast<Wide>(hashKeys[i].hi) << 64) | hashKeys[i].lo);
        return timing;
    }
}  // namespace ompl_infeas::cuda::detail
