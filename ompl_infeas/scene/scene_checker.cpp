#include "ompl_infeas/scene/scene_checker.h"

#include <limits>
#include <stdexcept>

#include "ompl_infeas/core/parallel_for.h"
#include "ompl_infeas/scene/limits.h"

namespace ompl_infeas::scene
{
    SceneChecker::SceneChecker(std::shared_ptr<const Scene> scene) : scene_(std::move(scene))
    {
        if (!scene_)
            throw std::invalid_argument("SceneChecker: no scene");
        view_ = scene_->view();
    }

    int SceneChecker::dimension() const
    {
        return scene_->dimension();
    }

    const Scene &SceneChecker::scene() const
    {
        return *scene_;
    }

    bool SceneChecker::collides(const double *q, CollisionWitness<double> *witness) const
    {
        const Robot &r = scene_->robot;
        if (insideLimits(r.lower.data(), r.upper.data(), q, dimension()))
            return configurationCollides(view_, q, witness);
        double excess = 0.0;
        for (int i = 0; i < dimension(); ++i)
        {
            if (!(q[i] >= r.lower[i] && q[i] <= r.upper[i]))  // NaN is outside too
                excess = std::max(excess, q[i] < r.lower[i] ? r.lower[i] - q[i]
                                          : q[i] > r.upper[i] ? q[i] - r.upper[i]
                                                              : std::numeric_limits<double>::infinity());
        }
        if (witness != nullptr)
            *witness = {kOutsideLimits, kOutsideLimits, -excess};
        return true;
    }

    void SceneChecker::checkBatch(const double *configurations, std::size_t count, std::uint8_t *collides,
                                  CollisionWitness<double> *witnesses, unsigned threads) const
    {
        const auto n = static_cast<std::size_t>(dimension());
        parallelFor(
            count, resolveThreadCount(threads),
            [&](std::size_t begin, std::size_t end, std::size_t) {
                for (std::size_t k = begin; k < end; ++k)
                    collides[k] = this->collides(configurations + k * n, witnesses ? witnesses + k : nullptr) ? 1 : 0;
            },
            64);
    }

    double SceneChecker::clearance(const double *q) const
    {
        RigidTransform<double> poses[kMaxLinks];
        forwardKinematics(view_, q, poses);
        double best = std::numeric_limits<double>::infinity();
        for (int k = 0; k < view_.sphereCount; ++k)
        {
            double c[3];
            sphereCentre(view_, poses, k, c);
            for (int o = 0; o < view_.obstacleCount; ++o)
                best = std::min(best, sphereMargin(view_.obstacles[o], c, view_.spheres[k].radius));
        }
        return best;
    }
}  // namespace ompl_infeas::scene
