// InfeasibilityPRM end to end on the CPU: proofs for infeasible scenes, paths for their twins.
#include <chrono>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <string>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/scene/ompl_setup.h"
#include "temporary_file.h"
#include "test_time.h"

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
    Run plan(const std::string &scene, double seconds, unsigned seed, const std::string &collidingLabels = "")
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        static const bool seeded = (ompl::RNG::setSeed(seed), true);
        (void)seeded;
        auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/" + scene);
        auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
        if (!collidingLabels.empty())
            REQUIRE(planner->params().setParam("colliding_labels", collidingLabels));
        setup->setPlanner(planner);
        const ob::PlannerStatus status = setup->solve(test_support::proofSeconds(seconds));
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
    // About 5 s on an idle 2-core VM and 10-20 s beside other work; a CI run beside a sanitizer
    // run needed more than 30 s, so the budget leaves room for a loaded machine.
    const Run run = plan("point2d_enclosed_goal.yaml", 90.0, 1);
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

TEST_CASE("with the paper's labels (colliding samples outer) the enclosed goal is proven too", "[planner]")
{
    const Run run = plan("point2d_enclosed_goal.yaml", 60.0, 1, "outer");
    REQUIRE(run.status == ob::PlannerStatus::INFEASIBLE);
    REQUIRE(run.proof);
    CHECK(proof::verifyProof(*run.proof, validity(run.setup)).valid);
}

TEST_CASE("each cycle reports where its free points joined the roadmap", "[planner]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml");
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    REQUIRE(planner->params().setParam("colliding_labels", "outer"));  // several cycles with free points
    std::size_t returnedBefore = 0, cyclesWithFree = 0, mismatches = 0, unconnectedOverElsewhere = 0;
    planner->setCycleCallback([&](const CycleReport &r) {
        const std::size_t returned = r.freePoints - returnedBefore;  // the report's count is a total
        returnedBefore = r.freePoints;
        const MilestonePlacement &p = r.freePlacement;
        cyclesWithFree += returned > 0 ? 1 : 0;
        mismatches += p.start + p.goal + p.elsewhere == returned ? 0 : 1;
        unconnectedOverElsewhere += p.unconnected > p.elsewhere ? 1 : 0;
    });
    setup->setPlanner(planner);
    REQUIRE(setup->solve(test_support::proofSeconds(60.0)) == ob::PlannerStatus::INFEASIBLE);
    CHECK(cyclesWithFree > 0);
    CHECK(mismatches == 0);
    CHECK(unconnectedOverElsewhere == 0);
}

TEST_CASE("colliding_labels is settable by name and rejects other values", "[planner]")
{
    auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml");
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    CHECK(planner->getCollidingLabels() == "outer");
    CHECK(planner->params().setParam("colliding_labels", "nearest"));
    CHECK(planner->params().setParam("colliding_labels", "outer"));
    CHECK(planner->getCollidingLabels() == "outer");
    CHECK_THROWS_WITH(planner->setCollidingLabels("inner"), Catch::Matchers::ContainsSubstring("colliding_labels must be 'outer' or 'nearest', got 'inner'"));
    CHECK(planner->getCollidingLabels() == "outer");
}

TEST_CASE("inner_class names the component that trains as inner, and the proof says which", "[planner]")
{
    for (const std::string side : {"start", "goal"})
    {
        DYNAMIC_SECTION("inner_class=" << side)
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            ompl::RNG::setSeed(1);
            auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml");
            auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
            REQUIRE(planner->params().setParam("inner_class", side));
            CHECK(planner->getInnerClass() == side);
            std::size_t trained = 0, otherSide = 0;
            planner->setCycleCallback([&](const CycleReport &r) {
                if (r.innerSide.empty())
                    return;
                ++trained;
                otherSide += r.innerSide == side ? 0 : 1;
            });
            setup->setPlanner(planner);
            // The goal's enclosure is proven with the goal inner; with the start inner (the
            // whole outside, thinned to svm_inner_rows) no proof came in 120 s (docs/planner.md,
            // "Which component is inner"), so that run only checks the side for a few cycles.
            const ob::PlannerStatus status = setup->solve(side == "goal" ? test_support::proofSeconds(60.0) : 3.0);
            CHECK(trained > 0);
            CHECK(otherSide == 0);
            if (side == "goal")
            {
                REQUIRE(status == ob::PlannerStatus::INFEASIBLE);
                REQUIRE(planner->getProof());
                CHECK(planner->getProof()->innerSide == side);
                CHECK(proof::verifyProof(*planner->getProof(), validity(setup)).valid);
            }
        }
    }
    auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml");
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    CHECK(planner->getInnerClass() == "fewer");
    CHECK_THROWS_WITH(planner->setInnerClass("smaller"),
                      Catch::Matchers::ContainsSubstring("inner_class must be 'fewer', 'spread', 'start' or 'goal', got 'smaller'"));
    CHECK_THROWS(planner->params().setParam("inner_class", "both"));
    CHECK(planner->getInnerClass() == "fewer");
}

TEST_CASE("the learning parameters are settable by name and reject bad values", "[planner]")
{
    auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml");
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    CHECK(planner->getSvmGammaRule() == "scale");
    CHECK(planner->params().setParam("svm_gamma_rule", "gap"));
    CHECK(planner->getSvmGammaRule() == "gap");
    CHECK_THROWS_WITH(planner->setSvmGammaRule("wide"), Catch::Matchers::ContainsSubstring("'scale' or 'gap'"));
    CHECK(planner->getSvmGammaRule() == "gap");
    CHECK(planner->getSvmWarmStart());
    CHECK(planner->params().setParam("svm_warm_start", "0"));
    CHECK_FALSE(planner->getSvmWarmStart());
    CHECK(planner->getInnerSamples() == 0);
    CHECK(planner->params().setParam("inner_samples", "300"));
    CHECK(planner->getInnerSamples() == 300);
    CHECK_THROWS_WITH(planner->setInnerSamples(-1), Catch::Matchers::ContainsSubstring("inner_samples must be >= 0"));
    CHECK(planner->getFreePointSamples() == 0);
    CHECK(planner->params().setParam("free_point_samples", "20"));
    CHECK(planner->getFreePointSamples() == 20);
    CHECK_THROWS_WITH(planner->setFreePointSamples(-2),
                      Catch::Matchers::ContainsSubstring("free_point_samples must be >= 0"));
    CHECK(planner->getFreePointSamples() == 20);
    CHECK(planner->getKeptCollisions() == "first");
    CHECK(planner->params().setParam("kept_collisions", "recent"));
    CHECK(planner->getKeptCollisions() == "recent");
    CHECK_THROWS_WITH(planner->setKeptCollisions("all"), Catch::Matchers::ContainsSubstring("'first' or 'recent'"));
    CHECK(planner->getKeptCollisions() == "recent");
    CHECK(planner->getInnerThinning() == "even");
    CHECK(planner->params().setParam("inner_thinning", "boundary"));
    CHECK(planner->getInnerThinning() == "boundary");
    CHECK_THROWS_WITH(planner->setInnerThinning("nearest"), Catch::Matchers::ContainsSubstring("'even' or 'boundary'"));
    CHECK_THROWS(planner->params().setParam("inner_thinning", "random"));
    CHECK(planner->getInnerThinning() == "boundary");
    CHECK(planner->getSvmInnerRows() == 3000);
    CHECK(planner->getSvmOuterRows() == 8000);
    CHECK(planner->params().setParam("svm_inner_rows", "12000"));
    CHECK(planner->params().setParam("svm_outer_rows", "16000"));
    CHECK(planner->getSvmInnerRows() == 12000);
    CHECK(planner->getSvmOuterRows() == 16000);
    CHECK_THROWS_WITH(planner->setSvmOuterRows(0), Catch::Matchers::ContainsSubstring("svm_outer_rows must be >= 1"));
    CHECK(planner->getSvmOuterRows() == 16000);
}

TEST_CASE("the numeric parameters refuse values the planner cannot use and keep the last good one", "[planner]")
{
    // Before 2026-12-21 these were clamped (subdivision, seeds_per_cycle, threads) or read as
    // "auto" (a negative lambda) without a word; a value set by name now fails where it is set.
    auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml");
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    using Catch::Matchers::ContainsSubstring;
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    CHECK(planner->params().setParam("lambda", "0.02"));
    CHECK_THROWS_WITH(planner->setLambda(-0.01), ContainsSubstring("lambda must be a finite number >= 0, got -0.01"));
    CHECK_THROWS_WITH(planner->setLambda(nan), ContainsSubstring("lambda must be a finite number >= 0"));
    CHECK(planner->getLambda() == 0.02);
    CHECK_THROWS_WITH(planner->setSubdivision(0), ContainsSubstring("subdivision must be >= 1, got 0"));
    CHECK(planner->getSubdivision() == 4);
    CHECK_THROWS_WITH(planner->setSvmGamma(-1.0), ContainsSubstring("svm_gamma must be a finite number >= 0"));
    CHECK_THROWS_WITH(planner->setSvmC(0.0), ContainsSubstring("svm_c must be a finite number > 0, got 0"));
    CHECK_THROWS_WITH(planner->setSvmC(inf), ContainsSubstring("svm_c must be a finite number > 0, got inf"));
    CHECK(planner->getSvmC() == 1e4);
    CHECK_THROWS_WITH(planner->setSeedsPerCycle(0), ContainsSubstring("seeds_per_cycle must be >= 1, got 0"));
    CHECK_THROWS_WITH(planner->setRoadmapSlice(-0.5), ContainsSubstring("roadmap_slice must be a finite number >= 0"));
    CHECK_THROWS_WITH(planner->setMemoryCap(-64.0), ContainsSubstring("memory_cap_mb must be a finite number >= 0"));
    CHECK_THROWS_WITH(planner->setRefineTolerance(nan), ContainsSubstring("refine_tolerance must be a finite number >= 0"));
    CHECK_THROWS_WITH(planner->setThreads(-1), ContainsSubstring("threads must be >= 0, got -1"));
    CHECK_THROWS_WITH(planner->setEdgeBudget(-1.0), ContainsSubstring("edge_budget must be a finite number >= 0"));
    CHECK_THROWS_WITH(planner->setPatchWidth(0.0), ContainsSubstring("patch_width must be a finite number > 0, got 0"));
    CHECK_THROWS(planner->params().setParam("threads", "-3"));
    CHECK(planner->getThreads() == 0);
    CHECK(planner->getSeedsPerCycle() == 40);
}

TEST_CASE("with inner and free-point samples, a cold SVM start and the gap kernel rule the enclosed goal is still proven",
          "[planner]")
{
    // The same scene as the default test, with every opt-in learning setting on: they change
    // the surfaces proposed, never what a proof must pass (verifyProof).
    auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml");
    ompl::RNG::setSeed(2);
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    REQUIRE(planner->params().setParam("colliding_labels", "nearest"));
    REQUIRE(planner->params().setParam("svm_gamma_rule", "gap"));
    REQUIRE(planner->params().setParam("svm_warm_start", "0"));
    REQUIRE(planner->params().setParam("inner_samples", "200"));
    REQUIRE(planner->params().setParam("free_point_samples", "10"));
    REQUIRE(planner->params().setParam("inner_thinning", "boundary"));
    REQUIRE(planner->params().setParam("kept_collisions", "recent"));
    REQUIRE(planner->params().setParam("svm_inner_rows", "400"));  // thinned from the early cycles on
    setup->setPlanner(planner);
    // Alone it proves in about half a second; beside the planar proof on 2 cores, the timed
    // roadmap growth gives other cycles, and one fresh-clone run (2026-12-18) ran past 60 s.
    const ompl::base::PlannerStatus status = setup->solve(test_support::proofSeconds(240.0));
    REQUIRE(status == ompl::base::PlannerStatus::INFEASIBLE);
    REQUIRE(planner->getProof() != nullptr);
    CHECK(proof::verifyProof(*planner->getProof(), validity(setup)).valid);
}

TEST_CASE("the point robot's open twin gets a path, never INFEASIBLE", "[planner]")
{
    for (unsigned seed = 1; seed <= 50; ++seed)
    {
        const Run run = plan("point2d_open_goal.yaml", 10.0, seed);
        INFO("seed " << seed);
        CHECK(run.status != ob::PlannerStatus::INFEASIBLE);
        CHECK(run.status == ob::PlannerStatus::EXACT_SOLUTION);
    }
}

TEST_CASE("the planar arm's post is proven infeasible, and the proof verifies", "[planner]")
{
    // A correctness test, not a timing one: on 2 cores, beside the 4-D test, the time to proof of
    // this scene ranged from about 100 s to 490 s in fresh-clone runs (SVM training dominates).
    const Run run = plan("planar3_post.yaml", 900.0, 2);
    REQUIRE(run.status == ob::PlannerStatus::INFEASIBLE);
    REQUIRE(run.proof);
    const proof::ProofVerdict verdict = proof::verifyProof(*run.proof, validity(run.setup));
    CHECK(verdict.valid);
}

TEST_CASE("a generic OMPL problem: a 4-D hypercube shell around the goal is proven infeasible", "[planner]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(4);  // this test case runs in its own process (see plan above)
    auto space = std::make_shared<ob::RealVectorStateSpace>(4);
    space->setBounds(-1.0, 1.0);
    og::SimpleSetup setup(space);
    // Invalid where the max-norm distance to (0.3, 0.3, 0.3, 0.3) is in [0.2, 0.5]: a closed,
    // thick hypercube shell around the goal (thick enough for a smooth surface to fit inside).
    setup.setStateValidityChecker([](const ob::State *s) {
        const double *q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        double d = 0.0;
        for (int i = 0; i < 4; ++i)
            d = std::max(d, std::abs(q[i] - 0.3));
        return d < 0.2 || d > 0.5;
    });
    ob::ScopedState<> start(space), goal(space);
    for (int i = 0; i < 4; ++i)
    {
        start[i] = -0.8;
        goal[i] = 0.3;
    }
    setup.setStartAndGoalStates(start, goal);
    auto planner = std::make_shared<InfeasibilityPRM>(setup.getSpaceInformation());
    CHECK(planner->params().setParam("lambda", "0.03"));
    CHECK(planner->params().setParam("subdivision", "3"));
    CHECK(planner->getLambda() == 0.03);
    setup.setPlanner(planner);
    // 80-350 s in fresh-clone runs on 2 cores; one on a loaded machine needed more than 300 s.
    REQUIRE(setup.solve(test_support::proofSeconds(900.0)) == ob::PlannerStatus::INFEASIBLE);
    const auto proof = planner->getProof();
    REQUIRE(proof);
    const proof::ProofVerdict verdict = proof::verifyProof(*proof, [si = setup.getSpaceInformation()](const double *q) {
        ob::ScopedState<> s(si->getStateSpace());
        for (int i = 0; i < 4; ++i)
            s[i] = q[i];
        return si->satisfiesBounds(s.get()) && si->isValid(s.get());
    });
    CHECK(verdict.valid);
    ob::PlannerData data(setup.getSpaceInformation());
    planner->getPlannerData(data);
    CHECK(data.properties["proof found BOOLEAN"] == "1");
    CHECK(std::stoi(data.properties["traced edges INTEGER"]) == static_cast<int>(proof->edges.size()));
}

TEST_CASE("invalid start or goal, a non-RealVector space, clear and solve again, ptc", "[planner]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    {
        auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_open_goal.yaml");
        ob::ScopedState<> inWall(setup->getStateSpace()), free(setup->getStateSpace());
        inWall[0] = 0.4;
        inWall[1] = 0.18;
        free[0] = -0.6;
        free[1] = -0.6;
        setup->setPlanner(std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation()));
        setup->setStartAndGoalStates(inWall, free);
        CHECK(setup->solve(1.0) == ob::PlannerStatus::INVALID_START);
        setup->setStartAndGoalStates(free, inWall);
        setup->getPlanner()->clear();
        CHECK(setup->solve(1.0) == ob::PlannerStatus::INVALID_GOAL);
    }
    {
        auto se2 = std::make_shared<ob::SE2StateSpace>();
        ob::RealVectorBounds b(2);
        b.setLow(-1);
        b.setHigh(1);
        se2->setBounds(b);
        og::SimpleSetup setup(se2);
        setup.setStateValidityChecker([](const ob::State *) { return true; });
        auto planner = std::make_shared<InfeasibilityPRM>(setup.getSpaceInformation());
        CHECK_THROWS_WITH(planner->setup(), Catch::Matchers::ContainsSubstring("needs a RealVectorStateSpace"));
        CHECK_THROWS_WITH(planner->setBackend("fpga"), Catch::Matchers::ContainsSubstring("backend must be 'auto', 'cpu' or 'cuda', got 'fpga'"));
        CHECK(planner->params().setParam("seeds_per_cycle", "12"));
        CHECK(planner->getSeedsPerCycle() == 12);
    }
    {
        // backend "cuda" needs a usable device at setup; "cpu" and "auto" never do.
        auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_open_goal.yaml");
        auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
        CHECK(planner->params().setParam("backend", "cuda"));
        if (cuda::available())
            CHECK_NOTHROW(planner->setup());
        else
            CHECK_THROWS_WITH(planner->setup(), Catch::Matchers::ContainsSubstring("no usable CUDA device"));
        CHECK(planner->params().setParam("backend", "cpu"));
        CHECK_NOTHROW(planner->setup());
        // devices: "all" or indices; a typo is refused when set, by name.
        CHECK(planner->getDevices() == "all");
        CHECK(planner->params().setParam("devices", "0, 0"));
        CHECK(planner->getDevices() == "0,0");
        CHECK_THROWS_WITH(planner->setDevices("gpu1"), Catch::Matchers::ContainsSubstring("devices 'gpu1'"));
        CHECK(planner->getDevices() == "0,0");
        // With the CPU backend the list is not looked at: no device is needed.
        CHECK(planner->params().setParam("devices", "7"));
        CHECK_NOTHROW(planner->setup());
    }
    {
        auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/point2d_open_goal.yaml");
        auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
        setup->setPlanner(planner);
        CHECK(setup->solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
        setup->clear();
        CHECK(setup->solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
        setup->clear();
        CHECK(setup->solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
    }
    {
        // The termination condition ends the solve promptly (a hang would exceed this by far).
        auto setup = scene::makeSimpleSetup(OMPL_INFEAS_SCENE_DIR "/planar3_post.yaml");
        setup->setPlanner(std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation()));
        const auto begin = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = setup->solve(0.5);
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        CHECK(status == ob::PlannerStatus::TIMEOUT);
        CHECK(elapsed < 3.0);
        CHECK_FALSE(setup->haveSolutionPath());
    }
}

TEST_CASE("verifyProof rejects tampered proofs; proof files round-trip and detect damage", "[planner][proof]")
{
    const Run run = plan("point2d_enclosed_goal.yaml", 60.0, 4);
    REQUIRE(run.status == ob::PlannerStatus::INFEASIBLE);
    const proof::ValidityFunction valid = validity(run.setup);
    REQUIRE(proof::verifyProof(*run.proof, valid).valid);
    auto reasons = [&](const proof::InfeasibilityProof &p) {
        const proof::ProofVerdict v = proof::verifyProof(p, valid);
        std::string all;
        for (const std::string &r : v.reasons)
            all += r + "\n";
        CHECK_FALSE(v.valid);
        return all;
    };
    {
        proof::InfeasibilityProof moved = *run.proof;  // a point moved into free space (the room)
        const Eigen::VectorXd inside = moved.toUnit(moved.goal);
        moved.points[0] = inside(0);
        moved.points[1] = inside(1);
        const std::string why = reasons(moved);
        CHECK_THAT(why, Catch::Matchers::ContainsSubstring("not on its edge"));
        CHECK_THAT(why, Catch::Matchers::ContainsSubstring("is valid (collision-free)"));
    }
    {
        proof::InfeasibilityProof open = *run.proof;  // an edge removed: the surface has a hole
        open.edges.erase(open.edges.begin() + 3);
        open.points.erase(open.points.begin() + 6, open.points.begin() + 8);
        CHECK_THAT(reasons(open), Catch::Matchers::ContainsSubstring("the surface is open"));
    }
    {
        proof::InfeasibilityProof oneSide = *run.proof;  // start and goal on one side
        oneSide.goal = Eigen::Vector2d(-0.7, 0.8);
        CHECK_THAT(reasons(oneSide), Catch::Matchers::ContainsSubstring("same side"));
    }
    {
        // Damage the fuzzer found (tests/fuzz/corpus/proof_file): a lattice 10^7 times finer
        // puts start and goal billions of lattice steps apart; checking the path would take
        // hours, so it is refused, and the proof with it.
        proof::InfeasibilityProof fine = *run.proof;
        fine.matrix *= 1e-7;
        fine.lambda *= 1e-7;
        CHECK_THAT(reasons(fine), Catch::Matchers::ContainsSubstring("steps (lambda or the matrix is not a planner's)"));
    }
    {
        // An edge at the key's limits: its cofaces' vertices would overflow; refused by name.
        // Both coordinates at the limit: the largest key, so the edges stay sorted.
        proof::InfeasibilityProof edge = *run.proof;
        const auto most = static_cast<std::int32_t>(coxeter::edgeKeyMaxCoordinate<2>());
        REQUIRE(coxeter::packEdgeKey<2>(coxeter::Edge<2>{coxeter::Vertex<2>{{most, most}}, 1}, edge.edges.back()));
        CHECK_THAT(reasons(edge), Catch::Matchers::ContainsSubstring("lattice coordinates are at the edge key's limits"));
    }
    const std::string file = test_support::temporaryFile("planner_tests_proof.bin");
    proof::saveProof(*run.proof, file);
    const proof::InfeasibilityProof loaded = proof::loadProof(file);
    CHECK(loaded.edges == run.proof->edges);
    CHECK(loaded.points == run.proof->points);
    CHECK(proof::verifyProof(loaded, valid).valid);
    {
        std::string bytes;
        {
            std::ifstream in(file, std::ios::binary);
            bytes.assign(std::istreambuf_iterator<char>(in), {});
        }
        std::ofstream(file + ".cut", std::ios::binary) << bytes.substr(0, bytes.size() - 9);
        CHECK_THROWS_WITH(proof::loadProof(file + ".cut"), Catch::Matchers::ContainsSubstring("truncated"));
        std::string flipped = bytes;
        flipped[flipped.size() - 5] = static_cast<char>(flipped[flipped.size() - 5] ^ 0x10);
        std::ofstream(file + ".bad", std::ios::binary) << flipped;
        CHECK_THROWS_WITH(proof::loadProof(file + ".bad"), Catch::Matchers::ContainsSubstring("corrupted"));
        std::ofstream(file + ".txt") << "not a proof\n";
        CHECK_THROWS_WITH(proof::loadProof(file + ".txt"), Catch::Matchers::ContainsSubstring("not an ompl_infeas proof"));
    }
}
