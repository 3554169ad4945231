// Every CUDA call and launch in kernels/ goes through these checks, which throw CudaError.
#ifndef OMPL_INFEAS_KERNELS_CUDA_CHECK_H
#define OMPL_INFEAS_KERNELS_CUDA_CHECK_H

#include <string>

#include <cuda_runtime_api.h>

#include "ompl_infeas/cuda/cuda_error.h"

namespace ompl_infeas::cuda::detail
{
    inline void check(cudaError_t status, const char *call, const char *file, int line)
    {
        if (status == cudaSuccess)
            return;
        // Clear a sticky "last error" left by a failed launch, so the next check reports its own.
        (void)cudaGetLastError();
        throw CudaError(static_cast<int>(status), std::string(call) + " failed at " + file + ":" +
                                                      std::to_string(line) + ": " + cudaGetErrorName(status) +
                                                      " (" + cudaGetErrorString(status) + ")");
    }
}  // namespace ompl_infeas::cuda::detail

#define OMPL_INFEAS_CUDA_CHECK(call) ::ompl_infeas::cuda::detail::check((call), #call, __FILE__, __LINE__)
// After a <<<...>>> launch: a bad configuration shows up in cudaGetLastError, a fault on sync.
#define OMPL_INFEAS_CUDA_CHECK_LAUNCH(name) \
    ::ompl_infeas::cuda::detail::check(cudaGetLastError(), "launch of " name, __FILE__, __LINE__)

namespace ompl_infeas::cuda::detail
{
    /// Makes \e device current for the calling thread; a device that does not exist is a
    /// CudaError naming \e who and the usable count.
    inline void selectDevice(int device, const char *who)
    {
        int count = 0;
        OMPL_INFEAS_CUDA_CHECK(cudaGetDeviceCount(&count));
        if (device < 0 || device >= count)
            throw CudaError(101, std::string(who) + ": device " + std::to_string(device) + " does not exist (" +
                                     std::to_string(count) + " usable)");
        OMPL_INFEAS_CUDA_CHECK(cudaSetDevice(device));
    }
}  // namespace ompl_infeas::cuda::detail

#endif
