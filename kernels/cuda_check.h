// Every CUDA call and launch in kernels/ goes through these checks, which throw CudaError.
#ifndef OMPL_INFEAS_KERNELS_CUDA_CHECK_H
#define OMPL_INFEAS_KERNELS_CUDA_CHECK_H

#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>

#include <cuda_runtime_api.h>

#include "ompl_infeas/cuda/cuda_error.h"

namespace ompl_infeas::cuda::detail
{
    /// cudaMalloc, unless a test planned this allocation to fail (cuda/fault_injection.h).
    cudaError_t deviceMalloc(void **pointer, std::size_t bytes);
    /// cudaGetLastError after a launch, unless a test planned this launch to fail.
    cudaError_t launchStatus();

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
    ::ompl_infeas::cuda::detail::check(::ompl_infeas::cuda::detail::launchStatus(), "launch of " name, __FILE__, __LINE__)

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

    /// Makes an object's device current for the calling thread while the scope lasts, and the
    /// thread's previous device current again after it. The CUDA runtime keeps the current
    /// device per host thread: an object made on device d may be called from another thread (a
    /// multi-GPU share's) or after other objects switched devices, so each public call and each
    /// destructor of a device object opens one of these on its own device.
    class DeviceScope
    {
    public:
        explicit DeviceScope(int device)
        {
            OMPL_INFEAS_CUDA_CHECK(cudaGetDevice(&previous_));
            if (device != previous_)
                OMPL_INFEAS_CUDA_CHECK(cudaSetDevice(device));
            switched_ = device != previous_;
        }
        ~DeviceScope()
        {
            if (switched_)
                (void)cudaSetDevice(previous_);
        }
        DeviceScope(const DeviceScope &) = delete;
        DeviceScope &operator=(const DeviceScope &) = delete;

    private:
        int previous_{0};
        bool switched_{false};
    };

    /// Destroys \e impl (a device object's state) with \e device current, so that its buffers
    /// are freed on the device that holds them whichever is current now. Never throws: when the
    /// device cannot be made current the state is destroyed anyway (its frees then fail quietly).
    template <typename Impl>
    void releaseOnDevice(int device, std::unique_ptr<Impl> &impl) noexcept
    {
        if (impl == nullptr)
            return;
        try
        {
            DeviceScope scope(device);
            impl.reset();
        }
        catch (...)
        {
            impl.reset();
        }
    }

    /// The bytes a backend object may hold on the current device: half of the free device
    /// memory (the planner's other device objects and other processes need the rest) on top of
    /// the \e held bytes it has already, and no more than \e cap when cap > 0.
    inline std::size_t deviceMemoryLimit(std::size_t held, std::size_t cap)
    {
        constexpr double freeShare = 0.5;
        std::size_t freeBytes = 0, total = 0;
        OMPL_INFEAS_CUDA_CHECK(cudaMemGetInfo(&freeBytes, &total));
        const std::size_t limit = static_cast<std::size_t>(freeShare * static_cast<double>(freeBytes)) + held;
        return cap > 0 ? std::min(limit, cap) : limit;
    }
}  // namespace ompl_infeas::cuda::detail

#endif
