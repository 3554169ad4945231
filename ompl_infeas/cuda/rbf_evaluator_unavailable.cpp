// The device RBF evaluator of a library built without the CUDA backend.
#include "ompl_infeas/cuda/rbf_evaluator.h"

#include "ompl_infeas/cuda/cuda_error.h"

namespace ompl_infeas::cuda
{
    struct DeviceRbfEvaluator::Impl
    {
    };

    DeviceRbfEvaluator::DeviceRbfEvaluator(const manifold::RbfView &, int)
    {
        throw CudaError(35, "DeviceRbfEvaluator: built without the CUDA backend (OMPL_INFEAS_CUDA=OFF)");
    }
    DeviceRbfEvaluator::~DeviceRbfEvaluator() = default;
    void DeviceRbfEvaluator::values(const double *, std::size_t, double *)
    {
    }
    int DeviceRbfEvaluator::dimension() const
    {
        return 0;
    }
    double DeviceRbfEvaluator::lastKernelMilliseconds() const
    {
        return 0.0;
    }
}  // namespace ompl_infeas::cuda
