#ifndef OMPL_INFEAS_SCENE_OMPL_SETUP_H
#define OMPL_INFEAS_SCENE_OMPL_SETUP_H

#include <memory>
#include <string>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/SimpleSetup.h>

#include "ompl_infeas/scene/scene_checker.h"

namespace ompl_infeas::scene
{
    /// \brief OMPL validity checker of a scene: valid = inside the joint limits and no robot
    /// sphere touching an obstacle; clearance() = the smallest sphere-obstacle margin.
    class SceneValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        SceneValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const SceneChecker> checker);

        bool isValid(const ompl::base::State *state) const override;
        double clearance(const ompl::base::State *state) const override;

        /// \brief The batch checker behind it (for planners that check many states at once).
        const std::shared_ptr<const SceneChecker> &checker() const
        {
            return checker_;
        }

    private:
        std::shared_ptr<const SceneChecker> checker_;
    };

    /// \brief A SimpleSetup for a scene: a bounded RealVectorStateSpace over the active joints
    /// (named after them), the scene's validity checker, start and goal.
    ompl::geometric::SimpleSetupPtr makeSimpleSetup(std::shared_ptr<const Scene> scene);

    /// \brief loadScene then makeSimpleSetup.
    ompl::geometric::SimpleSetupPtr makeSimpleSetup(const std::string &sceneFile);
}  // namespace ompl_infeas::scene

#endif
