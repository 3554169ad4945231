// The device collision checker of a library built without the CUDA backend.
#include "ompl_infeas/cuda/collision_checker.h"

#include "ompl_infeas/cuda/cuda_error.h"

namespace ompl_infeas::cuda
{
    struct DeviceCollisionChecker::Impl
    {
    };

    DeviceCollisionChecker::DeviceCollisionChecker(const scene::Scene &, int)
    {
        throw CudaError(35, "DeviceCollisionChecker: built without the CUDA backend (OMPL_INFEAS_CUDA=OFF)");
    }
    DeviceCollisionChecker::~DeviceCollisionChecker() = default;
    void DeviceCollisionChecker::checkBatch(const double *, std::size_t, std::uint8_t *)
    {
    }
    void DeviceCollisionChecker::checkUnitPointsOnDevice(const double *, std::size_t, const double *, const double *,
                                                         std::uint8_t *)
    {
    }
    int DeviceCollisionChecker::dimension() const
    {
        return 0;
    }

    int DeviceCollisionChecker::device() const
    {
        return 0;
    }
    double DeviceCollisionChecker::lastKernelMilliseconds() const
    {
        return 0.0;
    }
    std::size_t DeviceCollisionChecker::batchCapacity() const
    {
        return 0;
    }
}  // namespace ompl_infeas::cuda
