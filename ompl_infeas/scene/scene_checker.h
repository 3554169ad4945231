#ifndef OMPL_INFEAS_SCENE_SCENE_CHECKER_H
#define OMPL_INFEAS_SCENE_SCENE_CHECKER_H

#include <cstddef>
#include <cstdint>
#include <memory>

#include "ompl_infeas/scene/scene.h"

namespace ompl_infeas::scene
{
    /// \brief Batch collision checking of configurations of one scene on the CPU (the CUDA
    /// backend gets a twin with the same signature). A configuration is invalid when it is
    /// outside the joint limits or when a robot sphere touches an obstacle (or, where the scene
    /// asks for it, another sphere). Thread-safe.
    class SceneChecker
    {
    public:
        /// \brief Witness value of \e sphere and \e obstacle for a configuration outside the limits.
        static constexpr int kOutsideLimits = -1;

        explicit SceneChecker(std::shared_ptr<const Scene> scene);

        int dimension() const;
        const Scene &scene() const;

        /// \brief Is q (dimension() values) invalid? The witness, if asked for, names the
        /// sphere and obstacle (kOutsideLimits for both when q is outside the limits, with the
        /// margin minus the largest excess) and their margin.
        bool collides(const double *q, CollisionWitness<double> *witness = nullptr) const;

        /// \brief collides() for \e count configurations (row-major), on \e threads threads
        /// (0 = all): collides[k] = 1 or 0, witnesses[k] filled for colliding ones if given.
        void checkBatch(const double *configurations, std::size_t count, std::uint8_t *collides,
                        CollisionWitness<double> *witnesses = nullptr, unsigned threads = 0) const;

        /// \brief The smallest sphere-obstacle margin at q (signed distance; negative is
        /// penetration depth), or +infinity for a scene without obstacles.
        double clearance(const double *q) const;

    private:
        std::shared_ptr<const Scene> scene_;
        SceneView<double> view_;
    };
}  // namespace ompl_infeas::scene

#endif
