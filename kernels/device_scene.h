// A scene's arrays on the device, and the view of them that kernels take: what the collision
// kernel and facet certification's kernel both upload.
#ifndef OMPL_INFEAS_KERNELS_DEVICE_SCENE_H
#define OMPL_INFEAS_KERNELS_DEVICE_SCENE_H

#include <cstddef>

#include "device_buffer.h"
#include "ompl_infeas/scene/kinematic_chain.h"

namespace ompl_infeas::cuda::detail
{
    template <class T>
    DeviceBuffer<T> uploaded(const T *host, std::size_t count)
    {
        DeviceBuffer<T> buffer(count);
        if (count > 0)
            buffer.upload(host, count);
        return buffer;
    }

    /// \brief Device copies of a host view's links, spheres, obstacles and self pairs; view has
    /// the host view's counts and base with pointers to the copies.
    struct DeviceScene
    {
        DeviceBuffer<scene::ChainLink<double>> links;
        DeviceBuffer<scene::RobotSphere<double>> spheres;
        DeviceBuffer<scene::Obstacle<double>> obstacles;
        DeviceBuffer<int> selfPairs;
        scene::SceneView<double> view{};
    };

    inline DeviceScene uploadScene(const scene::SceneView<double> &host)
    {
        DeviceScene d;
        d.links = uploaded(host.links, static_cast<std::size_t>(host.linkCount));
        d.spheres = uploaded(host.spheres, static_cast<std::size_t>(host.sphereCount));
        d.obstacles = uploaded(host.obstacles, static_cast<std::size_t>(host.obstacleCount));
        d.selfPairs = uploaded(host.selfPairs, 2 * static_cast<std::size_t>(host.selfPairCount));
        d.view = host;
        d.view.links = d.links.data();
        d.view.spheres = d.spheres.data();
        d.view.obstacles = d.obstacles.data();
        d.view.selfPairs = d.selfPairs.data();
        return d;
    }
}  // namespace ompl_infeas::cuda::detail

#endif
