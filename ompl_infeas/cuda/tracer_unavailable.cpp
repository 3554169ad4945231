// The device tracer of a library built without the CUDA backend.
#include "ompl_infeas/cuda/tracer.h"

#include "ompl_infeas/cuda/cuda_error.h"

namespace ompl_infeas::cuda
{
    struct DeviceTracer::Impl
    {
    };

    DeviceTracer::DeviceTracer(const manifold::RbfView &, int)
    {
        throw CudaError(35, "DeviceTracer: built without the CUDA backend (OMPL_INFEAS_CUDA=OFF)");
    }
    DeviceTracer::DeviceTracer(const manifold::SphereView &, int)
    {
        throw CudaError(35, "DeviceTracer: built without the CUDA backend (OMPL_INFEAS_CUDA=OFF)");
    }
    DeviceTracer::~DeviceTracer() = default;
    tracing::TracedManifold DeviceTracer::trace(const coxeter::CoxeterTriangulation &, const Eigen::MatrixXd &,
                                                const tracing::BoundsBox &, const tracing::TracingOptions &)
    {
        return {};
    }
    void DeviceTracer::setMemoryCap(std::size_t)
    {
    }
    double DeviceTracer::lastKernelMilliseconds() const
    {
        return 0.0;
    }
    std::size_t DeviceTracer::lastLaunches() const
    {
        return 0;
    }
    void DeviceTracer::setPieceCapacity(std::size_t)
    {
    }
}  // namespace ompl_infeas::cuda
