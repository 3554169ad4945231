// Training sets shaped like the planner's: uniform configurations of a shipped scene in unit-cube
// coordinates, the free ones inside a ball around the goal against all others (colliding
// included), so that the boundary follows obstacle surfaces as the planner's does.
#ifndef OMPL_INFEAS_TESTS_SVM_TRAINING_DATA_H
#define OMPL_INFEAS_TESTS_SVM_TRAINING_DATA_H

#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ompl_infeas/scene/scene_checker.h"
#include "ompl_infeas/scene/scene.h"

namespace svm_training_data
{
    struct Data
    {
        Eigen::MatrixXd points;  // unit cube, one row each
        std::vector<signed char> labels;
    };

    inline Data sceneData(const std::string &sceneFile, std::size_t count, unsigned seed)
    {
        auto scene = std::make_shared<const ompl_infeas::scene::Scene>(ompl_infeas::scene::loadScene(sceneFile));
        const ompl_infeas::scene::SceneChecker checker(scene);
        const std::size_t n = scene->robot.lower.size();
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        Data d;
        d.points.resize(static_cast<Eigen::Index>(count), static_cast<Eigen::Index>(n));
        d.labels.resize(count);
        std::vector<double> q(n), goalUnit(n);
        for (std::size_t i = 0; i < n; ++i)
            goalUnit[i] = (scene->goal[i] - scene->robot.lower[i]) / (scene->robot.upper[i] - scene->robot.lower[i]);
        for (std::size_t k = 0; k < count; ++k)
        {
            double d2 = 0.0;
            for (std::size_t i = 0; i < n; ++i)
            {
                const double x = u(rng);
                d.points(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = x;
                q[i] = scene->robot.lower[i] + x * (scene->robot.upper[i] - scene->robot.lower[i]);
                d2 += (x - goalUnit[i]) * (x - goalUnit[i]);
            }
            d.labels[k] = d2 < 0.16 && !checker.collides(q.data()) ? 1 : -1;
        }
        return d;
    }
}  // namespace svm_training_data

#endif
