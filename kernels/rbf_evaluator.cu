// M at many points: one thread per point runs the shared manifold::evaluate (function_views.h),
// summing the support vectors in the CPU's order, so the values are the CPU's bit for bit.
#include "ompl_infeas/cuda/rbf_evaluator.h"

#include <mutex>
#include <vector>

#include "batched_launch.h"
#include "cuda_check.h"
#include "device_buffer.h"

namespace ompl_infeas::cuda
{
    namespace
    {
        __global__ void rbfValuesKernel(manifold::RbfView view, const double *points, std::size_t count,
                                        double *values)
        {
            const std::size_t stride = static_cast<std::size_t>(gridDim.x) * blockDim.x;
            for (std::size_t i = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x; i < count;
                 i += stride)
                values[i] = manifold::evaluate(view, points + i * static_cast<std::size_t>(view.dimension));
        }

        constexpr int kBlock = 128;
        constexpr std::size_t kStartCapacity = std::size_t{1} << 22;
    }  // namespace

    struct DeviceRbfEvaluator::Impl
    {
        manifold::RbfView view{};
        detail::DeviceBuffer<double> supportVectors, coefficients;
        std::size_t capacity{kStartCapacity};
        double kernelMilliseconds{0.0};
        std::mutex mutex;
    };

    DeviceRbfEvaluator::DeviceRbfEvaluator(const manifold::RbfView &host, int device) : impl_(new Impl)
    {
        detail::selectDevice(device, "DeviceRbfEvaluator");
        Impl &d = *impl_;
        const auto rows = static_cast<std::size_t>(manifold::centreCount(host));
        d.supportVectors = detail::DeviceBuffer<double>(rows * host.dimension);
        d.coefficients = detail::DeviceBuffer<double>(rows);
        if (rows > 0)
        {
            d.supportVectors.upload(host.supportVectors, rows * host.dimension);
            d.coefficients.upload(host.coefficients, rows);
        }
        d.view = host;
        d.view.supportVectors = d.supportVectors.data();
        d.view.coefficients = d.coefficients.data();
    }

    DeviceRbfEvaluator::~DeviceRbfEvaluator() = default;

    void DeviceRbfEvaluator::values(const double *points, std::size_t count, double *values)
    {
        Impl &d = *impl_;
        const std::lock_guard<std::mutex> lock(d.mutex);
        d.kernelMilliseconds = detail::runInBatches(
            points, static_cast<std::size_t>(d.view.dimension), values, count, d.capacity, kBlock,
            [&d](const double *in, std::size_t items, double *out, int grid) {
                rbfValuesKernel<<<grid, kBlock>>>(d.view, in, items, out);
                OMPL_INFEAS_CUDA_CHECK_LAUNCH("rbfValuesKernel");
            });
    }

    int DeviceRbfEvaluator::dimension() const
    {
        return impl_->view.dimension;
    }

    double DeviceRbfEvaluator::lastKernelMilliseconds() const
    {
        return impl_->kernelMilliseconds;
    }
}  // namespace ompl_infeas::cuda
