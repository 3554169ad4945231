// Every scene in scenes/: it loads, states its expectation, has collision-free start and goal;
// feasible ones are solved by RRTConnect; infeasible ones name a feasible twin.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "ompl_infeas/scene/ompl_setup.h"
#include "ompl_infeas/scene/scene_checker.h"

using namespace ompl_infeas::scene;
namespace fs = std::filesystem;

namespace
{
    std::vector<std::string> shippedScenes()
    {
        std::vector<std::string> files;
        for (const auto &entry : fs::directory_iterator(OMPL_INFEAS_SCENE_DIR))
            if (entry.path().extension() == ".yaml")
                files.push_back(entry.path().string());
        std::sort(files.begin(), files.end());
        return files;
    }

    bool rrtConnectSolves(const std::string &file, double seconds)
    {
        auto setup = makeSimpleSetup(file);
        setup->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup->getSpaceInformation()));
        setup->getSpaceInformation()->setStateValidityCheckingResolution(0.002);
        const ompl::base::PlannerStatus status = setup->solve(seconds);
        return status == ompl::base::PlannerStatus::EXACT_SOLUTION;
    }
}  // namespace

TEST_CASE("every shipped scene loads with a free start and goal and a stated expectation", "[scene][shipped]")
{
    const std::vector<std::string> files = shippedScenes();
    REQUIRE(files.size() >= 4);
    for (const std::string &file : files)
    {
        INFO(file);
        const auto scene = std::make_shared<const Scene>(loadScene(file));
        const SceneChecker checker(scene);
        CHECK(scene->expect != Expectation::Unstated);
        CHECK_FALSE(scene->description.empty());
        CHECK_FALSE(checker.collides(scene->start.data()));
        CHECK_FALSE(checker.collides(scene->goal.data()));
        if (scene->expect == Expectation::Infeasible)
        {
            REQUIRE_FALSE(scene->twin.empty());
            const Scene twin = loadScene((fs::path(file).parent_path() / scene->twin).string());
            CHECK(twin.expect == Expectation::Feasible);
            CHECK(twin.start == scene->start);
            CHECK(twin.goal == scene->goal);
        }
    }
}

TEST_CASE("RRTConnect solves every feasible twin and no infeasible scene", "[scene][shipped][planning]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (const std::string &file : shippedScenes())
    {
        INFO(file);
        const Scene scene = loadScene(file);
        if (scene.expect == Expectation::Feasible)
            CHECK(rrtConnectSolves(file, 10.0));
        else
            CHECK_FALSE(rrtConnectSolves(file, 1.0));  // a sanity check, not a proof
    }
}
