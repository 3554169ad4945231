// The fused collision kernel: one thread per configuration runs the shared limits test, forward
// kinematics and sphere-primitive tests (scene/kinematic_chain.h) and writes one byte. Sphere
// centres stay in registers and local memory; only the verdicts go back to the host.
#include "ompl_infeas/cuda/collision_checker.h"

#include <algorithm>
#include <string>
#include <vector>

#include "batched_launch.h"
#include "cuda_check.h"
#include "device_buffer.h"
#include "device_scene.h"
#include "ompl_infeas/scene/kinematic_chain.h"
#include "ompl_infeas/scene/limits.h"

namespace ompl_infeas::cuda
{
    namespace
    {
        __device__ std::uint8_t collidesAt(const scene::SceneView<double> &view, const double *lower,
                                           const double *upper, const double *q, int dimension)
        {
            return !scene::insideLimits(lower, upper, q, dimension) || scene::configurationCollides(view, q) ? 1 : 0;
        }

        __global__ void checkConfigurationsKernel(scene::SceneView<double> view, const double *lower,
                                                  const double *upper, int dimension, const double *configurations,
                                                  std::size_t count, std::uint8_t *collides)
        {
            const std::size_t stride = static_cast<std::size_t>(gridDim.x) * blockDim.x;
            for (std::size_t i = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x; i < count;
                 i += stride)
            {
                collides[i] = collidesAt(view, lower, upper, configurations + i * static_cast<std::size_t>(dimension),
                                         dimension);
            }
        }

        // The planner's mapping of a unit-cube point into the bounds (infeasibility_prm.cpp):
        // the same expression, so the same configuration bit for bit.
        __global__ void checkUnitPointsKernel(scene::SceneView<double> view, const double *lower, const double *upper,
                                              int dimension, const double *unitPoints, std::size_t count,
                                              const double *boxLower, const double *boxWidth, std::uint8_t *collides)
        {
            const std::size_t stride = static_cast<std::size_t>(gridDim.x) * blockDim.x;
            for (std::size_t i = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x; i < count;
                 i += stride)
            {
                double q[scene::kMaxLinks];  // one joint per link at most
                const double *u = unitPoints + i * static_cast<std::size_t>(dimension);
                for (int j = 0; j < dimension; ++j)
                    q[j] = boxLower[j] + u[j] * boxWidth[j];
                collides[i] = collidesAt(view, lower, upper, q, dimension);
            }
        }

        template <class T>
        detail::DeviceBuffer<T> uploaded(const std::vector<T> &host)
        {
            return detail::uploaded(host.data(), host.size());
        }

        constexpr int kBlock = 128;
        constexpr std::size_t kStartCapacity = std::size_t{1} << 22;
    }  // namespace

    struct DeviceCollisionChecker::Impl
    {
        int dimension{0};
        int device{0};
        detail::DeviceScene deviceScene;  // its view is what the kernels take
        detail::DeviceBuffer<double> lower, upper;
        std::size_t capacity{kStartCapacity};
        double kernelMilliseconds{0.0};
    };

    DeviceCollisionChecker::DeviceCollisionChecker(const scene::Scene &scene, int device) : impl_(new Impl)
    {
        detail::selectDevice(device, "DeviceCollisionChecker");
        Impl &d = *impl_;
        d.device = device;
        d.dimension = scene.dimension();
        d.deviceScene = detail::uploadScene(scene.view());
        d.lower = uploaded(scene.robot.lower);
        d.upper = uploaded(scene.robot.upper);
    }

    DeviceCollisionChecker::~DeviceCollisionChecker()
    {
        detail::releaseOnDevice(impl_ != nullptr ? impl_->device : 0, impl_);
    }

    void DeviceCollisionChecker::checkBatch(const double *configurations, std::size_t count, std::uint8_t *collides)
    {
        Impl &d = *impl_;
        detail::DeviceScope scope(d.device);
        d.kernelMilliseconds = detail::runInBatches(
            configurations, static_cast<std::size_t>(d.dimension), collides, count, d.capacity, kBlock,
            [&d](const double *in, std::size_t items, std::uint8_t *out, int grid) {
                checkConfigurationsKernel<<<grid, kBlock>>>(d.deviceScene.view, d.lower.data(), d.upper.data(), d.dimension, in,
                                                            items, out);
                OMPL_INFEAS_CUDA_CHECK_LAUNCH("checkConfigurationsKernel");
            });
    }

    void DeviceCollisionChecker::checkUnitPointsOnDevice(const double *deviceUnitPoints, std::size_t count,
                                                         const double *lower, const double *width,
                                                         std::uint8_t *deviceCollides)
    {
        Impl &d = *impl_;
        if (count == 0)
            return;
        detail::DeviceScope scope(d.device);
        if (d.dimension > scene::kMaxLinks)
            throw CudaError(1, "DeviceCollisionChecker: " + std::to_string(d.dimension) +
                                   " joints, more than the fused check holds (" + std::to_string(scene::kMaxLinks) + ")");
        const auto n = static_cast<std::size_t>(d.dimension);
        detail::DeviceBuffer<double> boxLower(n), boxWidth(n);
        boxLower.upload(lower, n);
        boxWidth.upload(width, n);
        const std::size_t blocks = (count + kBlock - 1) / kBlock;
        const int grid = static_cast<int>(std::min<std::size_t>(blocks, 1u << 20));
        checkUnitPointsKernel<<<grid, kBlock>>>(d.deviceScene.view, d.lower.data(), d.upper.data(), d.dimension, deviceUnitPoints,
                                                count, boxLower.data(), boxWidth.data(), deviceCollides);
        OMPL_INFEAS_CUDA_CHECK_LAUNCH("checkUnitPointsKernel");
        // The buffers above are freed on return: wait for the kernel first.
        OMPL_INFEAS_CUDA_CHECK(cudaDeviceSynchronize());
    }

    int DeviceCollisionChecker::dimension() const
    {
        return impl_->dimension;
    }

    int DeviceCollisionChecker::device() const
    {
        return impl_->device;
    }

    double DeviceCollisionChecker::lastKernelMilliseconds() const
    {
        return impl_->kernelMilliseconds;
    }

    std::size_t DeviceCollisionChecker::batchCapacity() const
    {
        return impl_->capacity;
    }
}  // namespace ompl_infeas::cuda
