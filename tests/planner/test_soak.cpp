// Soak against false proofs (ctest label "soak", outside the default run): the hardening
// issue's 1,000 runs or more on feasible problems, never INFEASIBLE (50 runs of each of the 13
// feasible twins, 21 minute-long runs of the held-object twins, 9 of the cup and shelf twins,
// 400 random narrow passages from 2-D to 6-D with plain OMPL checkers), and 200 or more on
// infeasible ones, every proof verified (the point robot's room at both levels, and random 2-D
// shells with plain OMPL checkers).
// Each test case is its own ctest test, so `ctest -L soak -j2` spreads them.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <ompl/util/Console.h>

#include "narrow_passage.h"
#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/scene/ompl_setup.h"
#include "ompl_infeas/scene/scene_checker.h"

using namespace ompl_infeas;
namespace ob = ompl::base;
namespace og = ompl::geometric;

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

    // Runs \e count random narrow passages of the given dimensions (in turn) for 2 s each.
    void soakNarrowPassages(const std::vector<int> &dimensions, int count, unsigned seed, const std::string &label)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        std::mt19937 rng(seed);
        int paths = 0;
        for (int r = 0; r < count; ++r)
        {
            const int n = dimensions[static_cast<std::size_t>(r) % dimensions.size()];
            auto setup = narrowPassage(n, rng);
            setup->setPlanner(std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation()));
            const ob::PlannerStatus status = setup->solve(2.0);
            INFO("problem " << r << ", " << n << "-D");
            REQUIRE(status != ob::PlannerStatus::INFEASIBLE);
            paths += status == ob::PlannerStatus::EXACT_SOLUTION ? 1 : 0;
        }
        WARN(label << ": " << count << " runs, " << paths << " paths, 0 INFEASIBLE");
    }

    proof::ValidityFunction validityOf(const og::SimpleSetup &setup)
    {
        return [si = setup.getSpaceInformation()](const double *q) {
            ob::ScopedState<> s(si->getStateSpace());
            for (unsigned i = 0; i < si->getStateDimension(); ++i)
                s[i] = q[i];
            return si->satisfiesBounds(s.get()) && si->isValid(s.get());
        };
    }

    // A random infeasible 2-D problem with a plain OMPL checker: in [-1, 1]^2 the goal sits
    // inside a closed square shell (invalid where the max-norm distance to the goal is in
    // [inner, inner + thickness]); the start is outside it.
    og::SimpleSetupPtr randomShell(std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const double cx = -0.2 + 0.4 * u(rng), cy = -0.2 + 0.4 * u(rng);
        const double inner = 0.1 + 0.1 * u(rng), thickness = 0.12 + 0.15 * u(rng);
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(-1.0, 1.0);
        auto setup = std::make_shared<og::SimpleSetup>(space);
        setup->setStateValidityChecker([=](const ob::State *s) {
            const double *q = s->as<ob::RealVectorStateSpace::StateType>()->values;
            const double d = std::max(std::abs(q[0] - cx), std::abs(q[1] - cy));
            return d < inner || d > inner + thickness;
        });
        ob::ScopedState<> start(space), goal(space);
        start[0] = -0.9;
        start[1] = -0.9 + 1.8 * u(rng);
        goal[0] = cx;
        goal[1] = cy;
        setup->setStartAndGoalStates(start, goal);
        return setup;
    }

    using Verifier = std::function<proof::ProofVerdict(const proof::InfeasibilityProof &, const og::SimpleSetup &)>;

    // Solves \e count infeasible problems (\e make gives run r's) for 60 s each with the given
    // settings: none may get a path, every proof must pass \e verify. Returns the proofs.
    int soakProofs(int count, const std::string &label, const std::function<og::SimpleSetupPtr(int)> &make,
                   const std::vector<std::pair<std::string, std::string>> &settings, const Verifier &verify)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        int proofs = 0;
        for (int r = 0; r < count; ++r)
        {
            const og::SimpleSetupPtr setup = make(r);
            auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
            for (const auto &[name, value] : settings)
                REQUIRE(planner->params().setParam(name, value));
            setup->setPlanner(planner);
            const ob::PlannerStatus status = setup->solve(60.0);
            INFO(label << " run " << r);
            REQUIRE(status != ob::PlannerStatus::EXACT_SOLUTION);
            if (status != ob::PlannerStatus::INFEASIBLE)
                continue;
            const proof::ProofVerdict verdict = verify(*planner->getProof(), *setup);
            INFO((verdict.reasons.empty() ? std::string() : verdict.reasons.front()));
            REQUIRE(verdict.valid);
            ++proofs;
        }
        WARN(label << ": " << count << " runs, " << proofs << " proofs, all verified");
        return proofs;
    }

    const std::vector<std::string> heldTwins = {"ur5_5dof_ball_open.yaml", "ur5_6dof_ball_open.yaml",
                                                "packbot_5dof_ball_open.yaml", "lwa4d_6dof_ball_open.yaml",
                                                "ur5_6dof_key_open.yaml", "packbot_5dof_key_open.yaml",
                                                "lwa4d_6dof_key_open.yaml"};
}  // namespace

TEST_CASE("soak: 50 runs of each small and UR5 twin, never INFEASIBLE", "[soak]")
{
    soakTwins({"point2d_open_goal.yaml", "planar3_post_far.yaml", "ur5_5dof_cup_open.yaml", "ur5_6dof_cup_open.yaml",
               "ur5_5dof_ball_open.yaml", "ur5_6dof_ball_open.yaml", "ur5_6dof_key_open.yaml"},
              50, 2.0, {}, "small and UR5 twins");
}

TEST_CASE("soak: 50 runs of each PackBot and LWA4D twin, never INFEASIBLE", "[soak]")
{
    soakTwins({"packbot_5dof_crate_open.yaml", "lwa4d_6dof_shelf_open.yaml", "packbot_5dof_ball_open.yaml",
               "lwa4d_6dof_ball_open.yaml", "packbot_5dof_key_open.yaml", "lwa4d_6dof_key_open.yaml"},
              50, 2.0, {}, "PackBot and LWA4D twins");
}

// Two seconds rarely reach a trace in five or six dimensions; a minute with the time-to-proof
// benchmark's settings (inner_samples, the edge budget's coarser lattices) traces surfaces
// every cycle, the runs in which a false proof could happen.
TEST_CASE("soak: minute-long runs of the held-object scenes' twins with the benchmark's settings, never INFEASIBLE",
          "[soak]")
{
    soakTwins(heldTwins, 3, 60.0, {{"inner_samples", "500"}}, "held-object twins, 60 s runs");
}

// The settings that certified the hand-in-cup scenes and the Schunk shelf (benchmarks/RESULTS.md,
// "The hand-in-cup scenes certified"): samples around every free point, patches two simplices
// wide. Their twins must never be proven with them.
TEST_CASE("soak: minute-long runs of the cup and shelf twins with the settings that certified them, never INFEASIBLE",
          "[soak]")
{
    soakTwins({"ur5_5dof_cup_open.yaml", "ur5_6dof_cup_open.yaml", "lwa4d_6dof_shelf_open.yaml"}, 3, 60.0,
              {{"inner_samples", "500"},
               {"free_point_samples", "20"},
               {"proof_level", "certified"},
               {"patch_rounds", "16"},
               {"patch_width", "2"}},
              "cup and shelf twins, 60 s runs, certified settings");
}

TEST_CASE("soak: 200 random narrow passages in 2-D to 4-D, never INFEASIBLE", "[soak]")
{
    soakNarrowPassages({2, 3, 4}, 200, 2026, "narrow passages, 2-D to 4-D");
}

TEST_CASE("soak: 200 random narrow passages in 5-D and 6-D, never INFEASIBLE", "[soak]")
{
    soakNarrowPassages({5, 6}, 200, 2027, "narrow passages, 5-D and 6-D");
}

TEST_CASE("soak: 100 proofs of the point robot's room, every one verified", "[soak]")
{
    const int proofs = soakProofs(
        100, "room", [](int) { return scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml"); },
        {}, [](const proof::InfeasibilityProof &p, const og::SimpleSetup &setup) {
            return proof::verifyProof(p, validityOf(setup));
        });
    CHECK(proofs >= 90);
}

TEST_CASE("soak: 50 certified proofs of the point robot's room, every one certified by verify", "[soak]")
{
    const auto room = std::make_shared<const scene::Scene>(
        scene::loadScene(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml"));
    const scene::SceneChecker checker(room);
    const proof::CertificationModel model = proof::certificationModel(*room);
    const int proofs = soakProofs(
        50, "room, certified",
        [](int) { return scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml"); },
        {{"proof_level", "certified"}}, [&](const proof::InfeasibilityProof &p, const og::SimpleSetup &) {
            proof::ProofVerdict v = proof::verifyProof(p, [&checker](const double *q) { return !checker.collides(q); },
                                                       model, {});
            if (v.valid && v.level != "certified")
            {
                v.valid = false;
                v.reasons.push_back("verify reached level " + v.level + ", not certified");
            }
            return v;
        });
    CHECK(proofs >= 40);
}

TEST_CASE("soak: 100 random 2-D shells with plain OMPL checkers, every proof verified", "[soak]")
{
    std::mt19937 rng(2028);
    const int proofs = soakProofs(
        100, "random shells", [&rng](int) { return randomShell(rng); }, {},
        [](const proof::InfeasibilityProof &p, const og::SimpleSetup &setup) {
            return proof::verifyProof(p, validityOf(setup));
        });
    CHECK(proofs >= 80);
}
