// The device query of a library built without the CUDA backend (OMPL_INFEAS_CUDA=OFF).
#include "ompl_infeas/cuda/devices.h"

namespace ompl_infeas::cuda
{
    DeviceReport queryDevices()
    {
        DeviceReport report;
        report.whyNone = "built without the CUDA backend (OMPL_INFEAS_CUDA=OFF)";
        return report;
    }

    bool available()
    {
        return false;
    }
}  // namespace ompl_infeas::cuda
