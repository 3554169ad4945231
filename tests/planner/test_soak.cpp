// Soak against false proofs (ctest label "soak"): at least 1,000 runs on feasible problems and
// 200 on infeasible ones are the hardening issue's target; this file holds the planner issue's
// part: 50 runs of every feasible twin and 200 random narrow passages (2-D to 4-D), never
// INFEASIBLE; and 50 proofs of the point robot's room, every one verified.
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <ompl/util/Console.h>

#include "narrow_passage.h"
#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/scene/ompl_setup.h"

using namespace ompl_infeas;
namespace ob = ompl::base;

namespace
{
    // Runs each twin \e runs times for \e seconds with the given parameter settings; requires
    // that none is reported INFEASIBLE and reports how many found a path.
    void soakTwins(const std::vector<std::string> &files, int runs, double seconds,
                   const std::vector<std::pair<std::string, std::string>> &settings, const std::string &label)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        int total = 0, paths = 0;
        for (const std::string &file : files)
            for (int r = 0; r < runs; ++r)
            {
                auto setup = scene::makeSimpleSetup(std::string(OMPL_INFEAS_SCENE_DIR "/") + file);
                auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
                for (const auto &[name, value] : settings)
                    REQUIRE(planner->params().setParam(name, value));
                setup->setPlanner(planner);
                const ob::PlannerStatus status = setup->solve(seconds);
                INFO(file << " run " << r);
                REQUIRE(status != ob::PlannerStatus::INFEASIBLE);
                ++total;
                paths += status == ob::PlannerStatus::EXACT_SOLUTION ? 1 : 0;
            }
        WARN(label << ": " << total << " runs, " << paths << " paths, 0 INFEASIBLE");
    }

    const std::vector<std::string> heldTwins = {"ur5_5dof_ball_open.yaml", "ur5_6dof_ball_open.yaml",
                                                "packbot_5dof_ball_open.yaml", "lwa4d_6dof_ball_open.yaml",
                                                "ur5_6dof_key_open.yaml", "packbot_5dof_key_open.yaml",
                                                "lwa4d_6dof_key_open.yaml"};
}  // namespace

TEST_CASE("soak: 50 runs of every feasible twin, never INFEASIBLE", "[soak]")
{
    std::vector<std::string> twins = {"point2d_open_goal.yaml",       "planar3_post_far.yaml",
                                      "ur5_5dof_cup_open.yaml",       "ur5_6dof_cup_open.yaml",
                                      "packbot_5dof_crate_open.yaml", "lwa4d_6dof_shelf_open.yaml"};
    twins.insert(twins.end(), heldTwins.begin(), heldTwins.end());
    soakTwins(twins, 50, 2.0, {}, "feasible twins");
}

// Two seconds rarely reach a trace in five or six dimensions; a minute with the time-to-proof
// benchmark's settings (inner_samples, the edge budget's coarser lattices) traces surfaces
// every cycle, the runs in which a false proof could happen.
TEST_CASE("soak: minute-long runs of the held-object scenes' twins with the benchmark's settings, never INFEASIBLE",
          "[soak]")
{
    soakTwins(heldTwins, 3, 60.0, {{"inner_samples", "500"}}, "held-object twins, 60 s runs");
}

TEST_CASE("soak: 200 random narrow passages, never INFEASIBLE", "[soak]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::mt19937 rng(2026);
    int paths = 0;
    for (int r = 0; r < 200; ++r)
    {
        auto setup = narrowPassage(2 + r % 3, rng);
        setup->setPlanner(std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation()));
        const ob::PlannerStatus status = setup->solve(2.0);
        INFO("problem " << r);
        REQUIRE(status != ob::PlannerStatus::INFEASIBLE);
        paths += status == ob::PlannerStatus::EXACT_SOLUTION ? 1 : 0;
    }
    WARN("narrow passages: 200 runs, " << paths << " paths, 0 INFEASIBLE");
}

TEST_CASE("soak: 50 proofs of the point robot's room, every one verified", "[soak]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    int proofs = 0;
    for (int r = 0; r < 50; ++r)
    {
        auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml");
        auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
        setup->setPlanner(planner);
        const ob::PlannerStatus status = setup->solve(60.0);
        INFO("run " << r);
        REQUIRE(status != ob::PlannerStatus::EXACT_SOLUTION);
        if (status != ob::PlannerStatus::INFEASIBLE)
            continue;
        const auto si = setup->getSpaceInformation();
        REQUIRE(proof::verifyProof(*planner->getProof(), [si](const double *q) {
                    ob::ScopedState<> s(si->getStateSpace());
                    s[0] = q[0];
                    s[1] = q[1];
                    return si->satisfiesBounds(s.get()) && si->isValid(s.get());
                }).valid);
        ++proofs;
    }
    WARN("room: 50 runs, " << proofs << " proofs, all verified");
    CHECK(proofs >= 45);
}
