#ifndef OMPL_INFEAS_CUDA_DEVICES_H
#define OMPL_INFEAS_CUDA_DEVICES_H

#include <cstddef>
#include <string>
#include <vector>

namespace ompl_infeas::cuda
{
    /// \brief One CUDA device as the runtime reports it.
    struct DeviceInfo
    {
        int index{0};
        std::string name;
        int computeMajor{0};
        int computeMinor{0};
        int multiprocessors{0};
        std::size_t totalBytes{0};
        std::size_t freeBytes{0};
    };

    /// \brief What the CUDA runtime can offer this process right now.
    struct DeviceReport
    {
        /// \brief False when the library was built without the CUDA backend.
        bool compiled{false};
        /// \brief CUDA runtime and driver versions as 1000*major + 10*minor (0 when unknown).
        int runtimeVersion{0};
        int driverVersion{0};
        /// \brief Usable devices; empty without a GPU or driver.
        std::vector<DeviceInfo> devices;
        /// \brief Why `devices` is empty, when it is (for example "no CUDA-capable device").
        std::string whyNone;
    };

    /// \brief Queries the CUDA runtime. Never throws and never aborts: a missing driver or device
    /// gives an empty device list with the reason in `whyNone`.
    DeviceReport queryDevices();

    /// \brief True when the CUDA backend is compiled in and at least one device is usable.
    bool available();
}  // namespace ompl_infeas::cuda

#endif
