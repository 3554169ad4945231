// Feasible problems must never be reported infeasible: the twins of the shipped scenes and
// random narrow passages (short runs here; tests/planner/test_soak.cpp runs many more).
#include <chrono>
#include <random>
#include <string>

#include <catch2/catch_test_macros.hpp>
#include <ompl/util/Console.h>

#include "narrow_passage.h"
#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/scene/ompl_setup.h"

using namespace ompl_infeas;
namespace ob = ompl::base;

TEST_CASE("feasible twins of the shipped scenes are never reported infeasible", "[planner][twins]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::pair<const char *, int> twins[] = {{"planar3_post_far.yaml", 10},
                                                  {"ur5_5dof_cup_open.yaml", 5},
                                                  {"ur5_6dof_cup_open.yaml", 5},
                                                  {"packbot_5dof_crate_open.yaml", 5},
                                                  {"lwa4d_6dof_shelf_open.yaml", 2},
                                                  {"ur5_5dof_ball_open.yaml", 2},
                                                  {"ur5_6dof_ball_open.yaml", 2},
                                                  {"packbot_5dof_ball_open.yaml", 2},
                                                  {"lwa4d_6dof_ball_open.yaml", 2},
                                                  {"ur5_6dof_key_open.yaml", 2},
                                                  {"packbot_5dof_key_open.yaml", 2},
                                                  {"lwa4d_6dof_key_open.yaml", 2}};
    for (const auto &[file, runs] : twins)
        for (int r = 0; r < runs; ++r)
        {
            auto setup = scene::makeSimpleSetup(std::string(OMPL_INFEAS_SCENE_DIR "/") + file);
            setup->setPlanner(std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation()));
            const auto begin = std::chrono::steady_clock::now();
            const ob::PlannerStatus status = setup->solve(5.0);
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            INFO(file << " run " << r);
            CHECK(status != ob::PlannerStatus::INFEASIBLE);
            CHECK((status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::TIMEOUT));
            CHECK(elapsed < 5.0 + 1.0);  // the termination condition is honoured mid-trace too
        }
}

TEST_CASE("random narrow-passage problems are never reported infeasible", "[planner][narrow]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::mt19937 rng(11);
    for (int r = 0; r < 12; ++r)
    {
        auto setup = narrowPassage(2 + r % 3, rng);
        setup->setPlanner(std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation()));
        const ob::PlannerStatus status = setup->solve(3.0);
        INFO("problem " << r);
        CHECK(status != ob::PlannerStatus::INFEASIBLE);
    }
}
