// M at many points: one thread per point runs the shared manifold::evaluate (function_views.h),
// summing the support vectors in the CPU's order, so the values are the CPU's bit for bit.
#include "ompl_infeas/cuda/rbf_evaluator.h"

#include <algorithm>
#include <mutex>
#include <vector>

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
        int count = 0;
        OMPL_INFEAS_CUDA_CHECK(cudaGetDeviceCount(&count));
        if (device < 0 || device >= count)
            throw CudaError(101, "DeviceRbfEvaluator: device " + std::to_string(device) + " does not exist (" +
                                     std::to_string(count) + " usable)");
        OMPL_INFEAS_CUDA_CHECK(cudaSetDevice(device));
        Impl &d = *impl_;
        const auto rows = static_cast<std::size_t>(host.count);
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
        d.kernelMilliseconds = 0.0;
        const auto n = static_cast<std::size_t>(d.view.dimension);
        cudaEvent_t begin = nullptr, end = nullptr;
        OMPL_INFEAS_CUDA_CHECK(cudaEventCreate(&begin));
        OMPL_INFEAS_CUDA_CHECK(cudaEventCreate(&end));
        struct Events
        {
            cudaEvent_t a, b;
            ~Events()
            {
                (void)cudaEventDestroy(a);
                (void)cudaEventDestroy(b);
            }
        } events{begin, end};
        std::size_t done = 0;
        while (done < count)
        {
            const std::size_t chunk = std::min(d.capacity, count - done);
            detail::DeviceBuffer<double> in, out;
            try
            {
                in = detail::DeviceBuffer<double>(chunk * n);
                out = detail::DeviceBuffer<double>(chunk);
            }
            catch (const CudaError &e)
            {
                if (!e.outOfMemory() || d.capacity <= static_cast<std::size_t>(kBlock))
                    throw;
                d.capacity /= 2;
                continue;
            }
            in.upload(points + done * n, chunk * n);
            const std::size_t blocks = (chunk + kBlock - 1) / kBlock;
            const int grid = static_cast<int>(std::min<std::size_t>(blocks, 1u << 20));
            OMPL_INFEAS_CUDA_CHECK(cudaEventRecord(begin));
            rbfValuesKernel<<<grid, kBlock>>>(d.view, in.data(), chunk, out.data());
            OMPL_INFEAS_CUDA_CHECK_LAUNCH("rbfValuesKernel");
            OMPL_INFEAS_CUDA_CHECK(cudaEventRecord(end));
            OMPL_INFEAS_CUDA_CHECK(cudaEventSynchronize(end));
            float ms = 0.0f;
            OMPL_INFEAS_CUDA_CHECK(cudaEventElapsedTime(&ms, begin, end));
            d.kernelMilliseconds += ms;
            out.download(values + done, chunk);
            done += chunk;
        }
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
