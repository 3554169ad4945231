#ifndef OMPL_INFEAS_CUDA_COLLISION_CHECKER_H
#define OMPL_INFEAS_CUDA_COLLISION_CHECKER_H

#include <cstddef>
#include <cstdint>
#include <memory>

#include "ompl_infeas/scene/scene.h"

namespace ompl_infeas::cuda
{
    /// \brief Checks configurations of a scene for collision on a CUDA device: joint limits,
    /// forward kinematics and sphere-primitive tests fused in one kernel over the shared
    /// host/device code, in double precision, so the verdicts equal scene::SceneChecker's.
    /// Only the verdicts cross the bus back.
    class DeviceCollisionChecker
    {
    public:
        /// \brief Uploads the scene to \e device. Throws CudaError when no device is usable or
        /// the library was built without the CUDA backend.
        explicit DeviceCollisionChecker(const scene::Scene &scene, int device = 0);
        ~DeviceCollisionChecker();
        DeviceCollisionChecker(const DeviceCollisionChecker &) = delete;
        DeviceCollisionChecker &operator=(const DeviceCollisionChecker &) = delete;

        /// \brief collides[k] = 1 when configuration k (row-major, dimension() values each)
        /// is outside the limits or collides, else 0. Batches are sized to the device memory;
        /// an out-of-memory answer halves the batch (down to one block) before it is an error.
        void checkBatch(const double *configurations, std::size_t count, std::uint8_t *collides);

        /// \brief The fused check of the CUDA backend's own kernels, device memory to device
        /// memory: collides[k] = 1 when unit-cube point k, mapped to lower + u * width (host
        /// arrays of dimension() values, the planner's mapping), is outside the limits or
        /// collides. Runs on the default stream after the caller's kernels; nothing crosses the
        /// bus. The verdicts equal checkBatch's on the mapped configurations.
        void checkUnitPointsOnDevice(const double *deviceUnitPoints, std::size_t count, const double *lower,
                                     const double *width, std::uint8_t *deviceCollides);

        int dimension() const;
        /// \brief The device it holds the scene on; each call makes it current while it lasts.
        int device() const;
        /// \brief Kernel time of the last checkBatch, from CUDA events, in milliseconds.
        double lastKernelMilliseconds() const;
        /// \brief Configurations per batch now (after any out-of-memory halving).
        std::size_t batchCapacity() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_infeas::cuda

#endif
