// The termination condition at every stage of a solve, and clear() at any time (the hardening
// issue's faults on the CPU): solve returns soon after the condition fires whatever stage it is
// in, leaves no thread behind, and the same planner then proves as before.
#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <memory>
#include <string>

#include <catch2/catch_test_macros.hpp>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/scene/ompl_setup.h"
#include "ompl_infeas/scene/scene_checker.h"
#include "test_time.h"

using namespace ompl_infeas;
namespace ob = ompl::base;
using Clock = std::chrono::steady_clock;

namespace
{
    const std::string kRoom = OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml";

    // The threads of this process (Linux): each is a directory of /proc/self/task.
    std::size_t threadCount()
    {
        const std::filesystem::directory_iterator tasks("/proc/self/task");
        return static_cast<std::size_t>(std::distance(begin(tasks), end(tasks)));
    }

    bool verifies(const InfeasibilityPRM &planner)
    {
        const auto room = std::make_shared<const scene::Scene>(scene::loadScene(kRoom));
        const scene::SceneChecker checker(room);
        return proof::verifyProof(*planner.getProof(), [&checker](const double *q) { return !checker.collides(q); })
            .valid;
    }
}  // namespace

TEST_CASE("the termination condition fired in each stage ends the solve soon and leaves no thread running",
          "[planner][ptc]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(3);
    auto setup = scene::makeSimpleSetup(kRoom);
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    planner->setBackend("cpu");  // the stages as the CPU runs them; the GPU's faults: tests/cuda
    setup->setPlanner(planner);
    setup->setup();
    CHECK(std::string(planner->getStage()) == "idle");
    // "verify" comes only in a cycle whose surface is a proof candidate: not every run stops there.
    for (const char *stage : {"roadmap", "learn", "seeds", "triangulate", "check", "verify"})
    {
        INFO("stage " << stage);
        const std::size_t before = threadCount();
        std::atomic<bool> fired{false};
        std::atomic<Clock::rep> firedAt{0};
        // Called from the solve thread and from tracing's workers alike.
        const ob::PlannerTerminationCondition inStage([&] {
            if (!fired.load() && std::strcmp(planner->getStage(), stage) == 0)
            {
                bool expected = false;
                if (fired.compare_exchange_strong(expected, true))
                    firedAt = Clock::now().time_since_epoch().count();
            }
            return fired.load();
        });
        const ob::PlannerStatus status =
            setup->solve(ob::plannerOrTerminationCondition(inStage, ob::timedPlannerTerminationCondition(120.0)));
        const Clock::time_point returned = Clock::now();
        CHECK(threadCount() == before);
        CHECK(std::string(planner->getStage()) == "idle");
        if (std::strcmp(stage, "verify") != 0)
            REQUIRE(fired.load());
        if (!fired.load())
            continue;
        CHECK((status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::INFEASIBLE));
        // A hang would exceed this by far; the 0.2 s target itself is measured, not asserted
        // (benchmarks/ptc_latency, benchmarks/RESULTS.md).
        const double overrun =
            std::chrono::duration<double>(returned - Clock::time_point(Clock::duration(firedAt.load()))).count();
        CHECK(overrun < 2.0);
        if (status == ob::PlannerStatus::TIMEOUT)
            CHECK_FALSE(setup->haveSolutionPath());
    }
    // Stopped six times, the planner (its roadmap kept) still proves the room.
    REQUIRE(setup->solve(test_support::proofSeconds(120.0)) == ob::PlannerStatus::INFEASIBLE);
    CHECK(verifies(*planner));
}

TEST_CASE("clear() before setup, twice in a row and between solves is harmless", "[planner][ptc]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(4);
    auto setup = scene::makeSimpleSetup(kRoom);
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    planner->clear();  // nothing to clear yet: no roadmap, no setup
    planner->clear();
    setup->setPlanner(planner);
    REQUIRE(setup->solve(test_support::proofSeconds(120.0)) == ob::PlannerStatus::INFEASIBLE);
    REQUIRE(planner->getProof());
    CHECK(verifies(*planner));
    planner->clear();
    planner->clear();
    CHECK_FALSE(planner->getProof());
    ob::PlannerData data(setup->getSpaceInformation());
    planner->getPlannerData(data);
    CHECK(data.properties["cycles INTEGER"] == "0");
    CHECK(data.properties["proof found BOOLEAN"] == "0");
    REQUIRE(setup->solve(test_support::proofSeconds(120.0)) == ob::PlannerStatus::INFEASIBLE);
    CHECK(verifies(*planner));
}
