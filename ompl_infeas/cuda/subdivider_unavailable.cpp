// The device subdivider of a library built without the CUDA backend.
#include "ompl_infeas/cuda/subdivider.h"

#include "ompl_infeas/cuda/cuda_error.h"

namespace ompl_infeas::cuda
{
    struct DeviceSubdivider::Impl
    {
    };

    DeviceSubdivider::DeviceSubdivider(const manifold::RbfView &, const SubdivisionGeometry &, int)
    {
        throw CudaError(35, "DeviceSubdivider: built without the CUDA backend (OMPL_INFEAS_CUDA=OFF)");
    }
    DeviceSubdivider::~DeviceSubdivider() = default;
    void DeviceSubdivider::subdivide(const std::int32_t *, const std::uint8_t *, std::size_t,
                                     tracing::FineCrossingBatch &)
    {
    }
    void DeviceSubdivider::uncovered(const coxeter::EdgeKey *, std::size_t, const std::int32_t *,
                                     const std::uint8_t *, std::size_t, std::vector<std::int32_t> &,
                                     std::vector<std::uint8_t> &)
    {
    }
    void DeviceSubdivider::checkPointsWith(DeviceCollisionChecker *, const double *, const double *)
    {
    }
    void DeviceSubdivider::setMemoryCap(std::size_t)
    {
    }
    int DeviceSubdivider::device() const
    {
        return 0;
    }

    std::size_t DeviceSubdivider::lastLaunches() const
    {
        return 0;
    }
    double DeviceSubdivider::lastKernelMilliseconds() const
    {
        return 0.0;
    }
}  // namespace ompl_infeas::cuda
