// The device query of the CUDA backend: what `ompl_infeas --version` and the planner's backend
// choice see. A machine without a driver or GPU is a normal answer here, not an error.
#include <string>

#include <cuda_runtime_api.h>

#include "ompl_infeas/cuda/devices.h"

namespace ompl_infeas::cuda
{
    DeviceReport queryDevices()
    {
        DeviceReport report;
        report.compiled = true;
        (void)cudaRuntimeGetVersion(&report.runtimeVersion);
        (void)cudaDriverGetVersion(&report.driverVersion);
        int count = 0;
        const cudaError_t status = cudaGetDeviceCount(&count);
        if (status != cudaSuccess)
        {
            (void)cudaGetLastError();
            report.whyNone = report.driverVersion == 0 ? std::string("no NVIDIA driver loaded (") +
                                                             cudaGetErrorName(status) + ")"
                                                       : std::string(cudaGetErrorString(status));
            return report;
        }
        for (int i = 0; i < count; ++i)
        {
            cudaDeviceProp prop{};
            if (cudaGetDeviceProperties(&prop, i) != cudaSuccess)
                continue;
            DeviceInfo info;
            info.index = i;
            info.name = prop.name;
            info.computeMajor = prop.major;
            info.computeMinor = prop.minor;
            info.multiprocessors = prop.multiProcessorCount;
            info.totalBytes = prop.totalGlobalMem;
            int previous = 0;
            if (cudaGetDevice(&previous) == cudaSuccess && cudaSetDevice(i) == cudaSuccess)
            {
                std::size_t freeBytes = 0, totalBytes = 0;
                if (cudaMemGetInfo(&freeBytes, &totalBytes) == cudaSuccess)
                    info.freeBytes = freeBytes;
                (void)cudaSetDevice(previous);
            }
            report.devices.push_back(info);
        }
        (void)cudaGetLastError();
        if (report.devices.empty())
            report.whyNone = "no usable CUDA device";
        return report;
    }

    bool available()
    {
        return !queryDevices().devices.empty();
    }
}  // namespace ompl_infeas::cuda
