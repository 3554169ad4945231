// A per-item kernel over host arrays, in device batches: upload the inputs, launch, time the
// launch with CUDA events, download one output per item. An out-of-memory answer halves the
// batch capacity (down to one block) before it becomes an error; the capacity is kept for the
// next call.
#ifndef OMPL_INFEAS_KERNELS_BATCHED_LAUNCH_H
#define OMPL_INFEAS_KERNELS_BATCHED_LAUNCH_H

#include <algorithm>
#include <cstddef>

#include "cuda_check.h"
#include "device_buffer.h"

namespace ompl_infeas::cuda::detail
{
    /// Two CUDA events around a launch, destroyed on every path out.
    class LaunchTimer
    {
    public:
        LaunchTimer()
        {
            OMPL_INFEAS_CUDA_CHECK(cudaEventCreate(&begin_));
            OMPL_INFEAS_CUDA_CHECK(cudaEventCreate(&end_));
        }
        ~LaunchTimer()
        {
            (void)cudaEventDestroy(begin_);
            (void)cudaEventDestroy(end_);
        }
        LaunchTimer(const LaunchTimer &) = delete;
        LaunchTimer &operator=(const LaunchTimer &) = delete;

        void start()
        {
            OMPL_INFEAS_CUDA_CHECK(cudaEventRecord(begin_));
        }
        /// Waits for the launch and returns its time in milliseconds.
        double stop()
        {
            mark();
            return elapsed();
        }
        /// Marks the end of the launch without waiting: a caller that reads a result back next
        /// waits there once, then asks elapsed().
        void mark()
        {
            OMPL_INFEAS_CUDA_CHECK(cudaEventRecord(end_));
        }
        /// The time from start() to mark(), in milliseconds, once the launch is done.
        double elapsed()
        {
            OMPL_INFEAS_CUDA_CHECK(cudaEventSynchronize(end_));
            float ms = 0.0f;
            OMPL_INFEAS_CUDA_CHECK(cudaEventElapsedTime(&ms, begin_, end_));
            return ms;
        }

    private:
        cudaEvent_t begin_{nullptr}, end_{nullptr};
    };

    /// Runs \e launch(deviceInputs, items, deviceOutputs, grid) over \e count items of
    /// \e inputsPerItem inputs each, in batches of at most \e capacity items; returns the
    /// kernel time in milliseconds, summed over the batches.
    template <class In, class Out, class Launch>
    double runInBatches(const In *inputs, std::size_t inputsPerItem, Out *outputs, std::size_t count,
                        std::size_t &capacity, int block, Launch &&launch)
    {
        LaunchTimer timer;
        double milliseconds = 0.0;
        std::size_t done = 0;
        while (done < count)
        {
            const std::size_t chunk = std::min(capacity, count - done);
            DeviceBuffer<In> in;
            DeviceBuffer<Out> out;
            try
            {
                in = DeviceBuffer<In>(chunk * inputsPerItem);
                out = DeviceBuffer<Out>(chunk);
            }
            catch (const CudaError &e)
            {
                if (!e.outOfMemory() || capacity <= static_cast<std::size_t>(block))
                    throw;
                capacity /= 2;  // a smaller batch, then try again
                continue;
            }
            in.upload(inputs + done * inputsPerItem, chunk * inputsPerItem);
            const std::size_t blocks = (chunk + block - 1) / block;
            const int grid = static_cast<int>(std::min<std::size_t>(blocks, 1u << 20));
            timer.start();
            launch(static_cast<const In *>(in.data()), chunk, out.data(), grid);
            milliseconds += timer.stop();
            out.download(outputs + done, chunk);
            done += chunk;
        }
        return milliseconds;
    }
}  // namespace ompl_infeas::cuda::detail

#endif
