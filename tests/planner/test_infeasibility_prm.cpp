// InfeasibilityPRM end to end on the CPU: proofs for infeasible scenes, paths for their twins.
#include <chrono>
#include <memory>
#include <string>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/scene/ompl_setup.h"

using namespace ompl_infeas;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Run
    {
        ob::PlannerStatus status;
        std::shared_ptr<const proof::InfeasibilityProof> proof;
        og::SimpleSetupPtr setup;
    };

    // OMPL seeds its generators once per process; later runs in a test continue the stream, so
    // each gets different samples (catch_discover_tests runs each test case in its own process).
    Run plan(const std::string &scene, double seconds, unsigned seed)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        static const bool seeded = (ompl::RNG::setSeed(seed), true);
        (void)seeded;
        auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/" + scene);
        auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
        setup->setPlanner(planner);
        const ob::PlannerStatus status = setup->solve(seconds);
        return {status, planner->getProof(), setup};
    }

    proof::ValidityFunction validity(const og::SimpleSetupPtr &setup)
    {
        return [si = setup->getSpaceInformation()](const double *q) {
            ob::ScopedState<> s(si->getStateSpace());
            for (unsigned i = 0; i < si->getStateDimension(); ++i)
                s[i] = q[i];
            return si->satisfiesBounds(s.get()) && si->isValid(s.get());
        };
    }
}  // namespace

TEST_CASE("the point robot's enclosed goal is proven infeasible, and the proof verifies", "[planner]")
{
    const Run run = plan("point2d_enclosed_goal.yaml", 30.0, 1);
    REQUIRE(run.status == ob::PlannerStatus::INFEASIBLE);
    REQUIRE(run.proof);
    CHECK_FALSE(run.setup->haveSolutionPath());
    const proof::ProofVerdict verdict = proof::verifyProof(*run.proof, validity(run.setup));
    INFO((verdict.reasons.empty() ? std::string() : verdict.reasons.front()));
    CHECK(verdict.valid);
    CHECK(verdict.level == "vertices");
    CHECK(verdict.pointsInvalid == run.proof->edges.size());
    CHECK(run.proof->crossings % 2 == 1);
}

TEST_CASE("the point robot's open twin gets a path, never INFEASIBLE", "[planner]")
{
    for (unsigned seed = 1; seed <= 5; ++seed)
    {
        const Run run = plan("point2d_open_goal.yaml", 10.0, seed);
        INFO("seed " << seed);
        CHECK(run.status != ob::PlannerStatus::INFEASIBLE);
        CHECK(run.status == ob::PlannerStatus::EXACT_SOLUTION);
    }
}

TEST_CASE("the planar arm's post is proven infeasible, and the proof verifies", "[planner]")
{
    const Run run = plan("planar3_post.yaml", 120.0, 2);
    REQUIRE(run.status == ob::PlannerStatus::INFEASIBLE);
    REQUIRE(run.proof);
    const proof::ProofVerdict verdict = proof::verifyProof(*run.proof, validity(run.setup));
    CHECK(verdict.valid);
}
