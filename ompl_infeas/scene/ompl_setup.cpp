#include "ompl_infeas/scene/ompl_setup.h"

#include <algorithm>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl_infeas/scene/motion_resolution.h"

namespace ompl_infeas::scene
{
    namespace ob = ompl::base;

    SceneValidityChecker::SceneValidityChecker(const ob::SpaceInformationPtr &si,
                                               std::shared_ptr<const SceneChecker> checker)
      : ob::StateValidityChecker(si), checker_(std::move(checker))
    {
        specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
    }

    bool SceneValidityChecker::isValid(const ob::State *state) const
    {
        return !checker_->collides(state->as<ob::RealVectorStateSpace::StateType>()->values);
    }

    double SceneValidityChecker::clearance(const ob::State *state) const
    {
        return checker_->clearance(state->as<ob::RealVectorStateSpace::StateType>()->values);
    }

    ompl::geometric::SimpleSetupPtr makeSimpleSetup(std::shared_ptr<const Scene> scene)
    {
        const int n = scene->dimension();
        auto space = std::make_shared<ob::RealVectorStateSpace>(n);
        ob::RealVectorBounds bounds(n);
        for (int i = 0; i < n; ++i)
        {
            bounds.setLow(i, scene->robot.lower[i]);
            bounds.setHigh(i, scene->robot.upper[i]);
            space->setDimensionName(i, scene->robot.jointNames[i]);
        }
        space->setBounds(bounds);
        auto setup = std::make_shared<ompl::geometric::SimpleSetup>(space);
        auto checker = std::make_shared<const SceneChecker>(scene);
        setup->setStateValidityChecker(std::make_shared<SceneValidityChecker>(setup->getSpaceInformation(), checker));
        ob::ScopedState<> start(space), goal(space);
        for (int i = 0; i < n; ++i)
        {
            start[i] = scene->start[i];
            goal[i] = scene->goal[i];
        }
        setup->setStartAndGoalStates(start, goal);
        // OMPL takes the step as a fraction of the space's largest extent.
        const double step = motionCheckStep(*scene);
        const double extent = space->getMaximumExtent();
        if (extent > 0.0)
            setup->getSpaceInformation()->setStateValidityCheckingResolution(std::min(0.01, step / extent));
        return setup;
    }

    ompl::geometric::SimpleSetupPtr makeSimpleSetup(const std::string &sceneFile)
    {
        return makeSimpleSetup(std::make_shared<const Scene>(loadScene(sceneFile)));
    }
}  // namespace ompl_infeas::scene
