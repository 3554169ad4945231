// The RBF-SVM manifold and seed sampling, on the point robot's enclosed room.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "ompl_infeas/learning/inner_side.h"
#include "ompl_infeas/learning/manifold_learner.h"
#include "ompl_infeas/learning/medial_labels.h"
#include "ompl_infeas/learning/pocket_samples.h"
#include "ompl_infeas/learning/seed_sampler.h"
#include "ompl_infeas/learning/training_set.h"
#include "ompl_infeas/learning/unit_cloud.h"
#include "ompl_infeas/learning/unit_box.h"
#include "ompl_infeas/scene/scene_checker.h"
#include "ompl_infeas/tracing/batch_triangulation.h"

using namespace ompl_infeas;
using Catch::Matchers::ContainsSubstring;

namespace
{
    struct RoomData
    {
        std::shared_ptr<const scene::Scene> scene;
        learning::UnitBox box{Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2)};
        Eigen::MatrixXd inner, outer;  // unit-cube coordinates
    };

    // Uniform samples labelled as the planner would: free samples of the goal's component (inside
    // the room) against everything else, colliding samples included.
    RoomData roomData(int samples, unsigned seed)
    {
        RoomData d;
        d.scene = std::make_shared<const scene::Scene>(scene::loadScene(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml"));
        d.box = learning::UnitBox(Eigen::Map<const Eigen::VectorXd>(d.scene->robot.lower.data(), 2),
                                  Eigen::Map<const Eigen::VectorXd>(d.scene->robot.upper.data(), 2));
        const scene::SceneChecker checker(d.scene);
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<Eigen::Vector2d> in, out;
        for (int k = 0; k < samples; ++k)
        {
            const Eigen::Vector2d unit(u(rng), u(rng));
            const Eigen::VectorXd q = d.box.fromUnit(unit);
            const bool insideRoom = q(0) > 0.2 && q(0) < 0.6 && q(1) > 0.2 && q(1) < 0.6;
            (insideRoom && !checker.collides(q.data()) ? in : out).push_back(unit);
        }
        d.inner.resize(static_cast<Eigen::Index>(in.size()), 2);
        d.outer.resize(static_cast<Eigen::Index>(out.size()), 2);
        for (std::size_t k = 0; k < in.size(); ++k)
            d.inner.row(static_cast<Eigen::Index>(k)) = in[k].transpose();
        for (std::size_t k = 0; k < out.size(); ++k)
            d.outer.row(static_cast<Eigen::Index>(k)) = out[k].transpose();
        return d;
    }
}  // namespace

TEST_CASE("the learned manifold is positive on the inner class and separates start from goal", "[learning]")
{
    const RoomData d = roomData(3000, 1);
    REQUIRE(d.inner.rows() > 50);
    const learning::LearnedManifold m = learning::learnManifold(d.inner, d.outer);
    CHECK(m.trainingAccuracy > 0.99);
    CHECK(m.function.supportVectorCount() > 0);
    CHECK(m.gamma > 0.0);
    const Eigen::VectorXd goal = d.box.toUnit(Eigen::Map<const Eigen::VectorXd>(d.scene->goal.data(), 2));
    const Eigen::VectorXd start = d.box.toUnit(Eigen::Map<const Eigen::VectorXd>(d.scene->start.data(), 2));
    CHECK(m.function.value(goal) > 0.0);
    CHECK(m.function.value(start) < 0.0);
    // The sign convention holds whichever class comes first.
    const learning::LearnedManifold swapped = learning::learnManifold(d.inner.bottomRows(d.inner.rows() - 1),
                                                                      d.outer, {});
    CHECK(swapped.function.value(goal) > 0.0);
}

TEST_CASE("seeds converge onto M = 0 inside the box, and the learned surface traces closed", "[learning]")
{
    const RoomData d = roomData(3000, 2);
    const learning::LearnedManifold m = learning::learnManifold(d.inner, d.outer);
    const tracing::BoundsBox unit{Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2)};
    Eigen::MatrixXd starts(10, 2);
    for (int k = 0; k < 10; ++k)
        starts.row(k) = d.inner.row(k);  // from inside, where M > 0
    const Eigen::MatrixXd seeds = learning::sampleSeeds(m.function, starts, unit);
    REQUIRE(seeds.rows() >= 5);
    for (Eigen::Index k = 0; k < seeds.rows(); ++k)
    {
        CHECK(std::abs(m.function.value(seeds.row(k).transpose())) <= 1e-8);
        CHECK(seeds.row(k).minCoeff() >= 0.0);
        CHECK(seeds.row(k).maxCoeff() <= 1.0);
    }
    // The surface wraps the room: a closed trace that stays inside the cube, most of whose
    // points lie in the walls (the planner's loop adds the free ones back to its roadmap).
    const auto fine = coxeter::CoxeterTriangulation::coxeter(2, 0.01, Eigen::Vector2d(0.0013, 0.0021));
    tracing::BatchOptions batch;
    batch.k = 4;
    const auto traced = tracing::batchTriangulate(m.function, fine, seeds, unit, {}, batch);
    REQUIRE(traced.fine.edges.size() > 50);
    CHECK_FALSE(traced.fine.leavesBounds);
    const scene::SceneChecker checker(d.scene);
    std::size_t colliding = 0;
    for (std::size_t k = 0; k < traced.fine.edges.size(); ++k)
    {
        const Eigen::VectorXd q = d.box.fromUnit(Eigen::Map<const Eigen::VectorXd>(traced.fine.points.data() + 2 * k, 2));
        colliding += checker.collides(q.data()) ? 1 : 0;
    }
    INFO(colliding << " of " << traced.fine.edges.size() << " points collide");
    CHECK(colliding > traced.fine.edges.size() / 2);
}

TEST_CASE("learning rejects empty classes and mismatched dimensions", "[learning]")
{
    CHECK_THROWS_WITH(learning::learnManifold(Eigen::MatrixXd(0, 2), Eigen::MatrixXd::Ones(3, 2)),
                      ContainsSubstring("both classes need points (inner 0, outer 3)"));
    CHECK_THROWS_WITH(learning::learnManifold(Eigen::MatrixXd::Ones(3, 2), Eigen::MatrixXd::Ones(3, 3)),
                      ContainsSubstring("same dimension"));
    CHECK_THROWS_WITH(learning::UnitBox(Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 1)), ContainsSubstring("axis 1"));
}

TEST_CASE("the training set maps into the unit cube, thins evenly and measures the gap to sampled points only",
          "[learning]")
{
    const Eigen::VectorXd lower = Eigen::Vector2d(-2.0, 0.0), width = Eigen::Vector2d(4.0, 10.0);
    // Inner: one configuration at the cube's centre. Outer: sampled configurations 0.1 away in
    // unit coordinates (first), then "manifold" points 0.01 away (last).
    const std::vector<std::vector<double>> inner{{0.0, 5.0}};
    std::vector<std::vector<double>> outer;
    for (int k = 0; k < 100; ++k)
    {
        const double a = 2.0 * M_PI * k / 100.0;
        outer.push_back({0.0 + 0.4 * std::cos(a), 5.0 + 1.0 * std::sin(a)});
    }
    const std::size_t sampled = outer.size();
    outer.push_back({0.04, 5.0});
    const learning::TrainingSet all = learning::selectTrainingSet(inner, outer, lower, width);
    CHECK(all.inner.rows() == 1);
    CHECK(std::abs(all.inner(0, 0) - 0.5) < 1e-12);
    CHECK(std::abs(all.inner(0, 1) - 0.5) < 1e-12);
    CHECK(all.outer.rows() == 101);
    CHECK(std::abs(all.medianGap - 0.01) < 1e-9);
    const learning::TrainingSet sampledOnly = learning::selectTrainingSet(inner, outer, lower, width, {}, sampled);
    CHECK(sampledOnly.outer.rows() == 101);  // still trained on, only not measured
    CHECK(std::abs(sampledOnly.medianGap - 0.1) < 1e-9);

    learning::TrainingCaps caps;
    caps.outer = 10;
    const learning::TrainingSet thin = learning::selectTrainingSet(inner, outer, lower, width, caps, sampled);
    CHECK(thin.outer.rows() <= 10);
    CHECK(thin.outer.rows() >= 9);
}

TEST_CASE("colliding samples join the class of their nearest free sample", "[learning]")
{
    const Eigen::VectorXd lower = Eigen::Vector2d(0.0, -1.0), width = Eigen::Vector2d(1.0, 2.0);
    // Inner free at x = 0.1, outer free at x = 0.9 (y = 0) and at (0.6, 0.4).
    const std::vector<std::vector<double>> inner{{0.1, 0.0}}, outer{{0.9, 0.0}, {0.6, 0.4}};
    // x = 0.3 is nearer the inner sample, 0.7 the outer one, 0.5 the outer one at (0.6, 0.4).
    // (0.1, 0.6) is nearer (0.6, 0.4) in configuration units (0.54 against 0.6) but nearer the
    // inner sample in the unit cube, where y counts half (0.3 against 0.51): distances are the
    // unit cube's, the SVM's feature space.
    const std::vector<std::vector<double>> colliding{{0.3, 0.0}, {0.7, 0.0}, {0.5, 0.0}, {0.1, 0.6}};
    const learning::NearestFreeClass freeClass(inner, outer, lower, width);
    CHECK(freeClass.nearerToInner(colliding[0]));
    CHECK_FALSE(freeClass.nearerToInner(colliding[1]));
    CHECK_FALSE(freeClass.nearerToInner(colliding[2]));
    CHECK(freeClass.nearerToInner(colliding[3]));
    // No inner sample: every colliding one stays outer; no outer sample: all go inner.
    const learning::NearestFreeClass noInner({}, outer, lower, width), noOuter(inner, {}, lower, width);
    for (const auto &q : colliding)
    {
        CHECK_FALSE(noInner.nearerToInner(q));
        CHECK(noOuter.nearerToInner(q));
    }
}

TEST_CASE("nearest-first thinning keeps the rows nearest the other class and spreads the rest", "[learning]")
{
    const Eigen::VectorXd lower = Eigen::VectorXd::Zero(1), width = Eigen::VectorXd::Ones(1);
    const std::vector<std::vector<double>> inner{{0.0}};
    std::vector<std::vector<double>> outer;
    for (int k = 1; k <= 100; ++k)
        outer.push_back({0.01 * k});  // distance to the inner row grows with k
    learning::TrainingCaps caps;
    caps.outer = 20;
    caps.nearestFirst = true;
    caps.farShare = 0.25;
    const learning::TrainingSet set = learning::selectTrainingSet(inner, outer, lower, width, caps);
    REQUIRE(set.outer.rows() == 20);
    // The 15 nearest (0.01 .. 0.15), then 5 spread over the other 85, in input order.
    for (int r = 0; r < 15; ++r)
        CHECK(std::abs(set.outer(r, 0) - 0.01 * (r + 1)) < 1e-12);
    CHECK(set.outer(15, 0) > 0.15);
    CHECK(set.outer(19, 0) > 0.8);
    for (int r = 16; r < 20; ++r)
        CHECK(set.outer(r, 0) > set.outer(r - 1, 0));
    // Under the cap nothing is dropped; evenly spaced thinning is unchanged by the option's absence.
    caps.outer = 200;
    CHECK(learning::selectTrainingSet(inner, outer, lower, width, caps).outer.rows() == 100);
    caps.outer = 20;
    caps.nearestFirst = false;
    CHECK(learning::selectTrainingSet(inner, outer, lower, width, caps).outer(1, 0) > 0.05);
}

TEST_CASE("boundary-first thinning of the inner class keeps its rows nearest the outer class", "[learning]")
{
    const Eigen::VectorXd lower = Eigen::VectorXd::Zero(1), width = Eigen::VectorXd::Ones(1);
    // Inner rows at 0.001 .. 0.1 (the outer class at 1.0: the last ones are the boundary),
    // outer rows spread over [0.5, 1.0]: more than its cap, and thinned evenly all the same.
    std::vector<std::vector<double>> inner, outer;
    for (int k = 1; k <= 100; ++k)
        inner.push_back({0.001 * k});
    for (int k = 0; k <= 50; ++k)
        outer.push_back({0.5 + 0.01 * k});
    learning::TrainingCaps caps;
    caps.inner = 20;
    caps.outer = 10;
    caps.innerBoundaryFirst = true;
    caps.innerFarShare = 0.25;
    const learning::TrainingSet set = learning::selectTrainingSet(inner, outer, lower, width, caps);
    REQUIRE(set.inner.rows() == 20);
    // 5 spread over the 85 farthest (in input order, first), then the 15 nearest 0.5.
    for (int r = 0; r < 5; ++r)
        CHECK(set.inner(r, 0) < 0.086);
    for (int r = 5; r < 20; ++r)
        CHECK(std::abs(set.inner(r, 0) - 0.001 * (86 + r - 5)) < 1e-12);
    // The outer class is thinned evenly: every fifth-or-so row, the first one kept.
    CHECK(set.outer.rows() <= 10);
    CHECK(std::abs(set.outer(0, 0) - 0.5) < 1e-12);
    CHECK(set.outer(1, 0) > 0.52);
    // Without the option the inner class is thinned evenly too.
    caps.innerBoundaryFirst = false;
    CHECK(learning::selectTrainingSet(inner, outer, lower, width, caps).inner(19, 0) < 0.1);
    CHECK(std::abs(learning::selectTrainingSet(inner, outer, lower, width, caps).inner(0, 0) - 0.001) < 1e-12);
}

TEST_CASE("the unit cloud's nearest distances equal a brute-force search", "[learning]")
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uniform(-3.0, 3.0);
    for (int n : {1, 2, 5, 6})
    {
        const Eigen::VectorXd lower = Eigen::VectorXd::Constant(n, -3.0), width = Eigen::VectorXd::Constant(n, 6.0);
        std::vector<std::vector<double>> rows(2000, std::vector<double>(static_cast<std::size_t>(n)));
        for (auto &r : rows)
            for (double &v : r)
                v = uniform(rng);
        rows.push_back(rows.front());  // duplicates and a cluster of equal rows
        for (int k = 0; k < 40; ++k)
            rows.push_back(rows[1]);
        const learning::UnitCloud cloud(rows, lower, width);
        REQUIRE(cloud.size() == rows.size());
        for (int probe = 0; probe < 300; ++probe)
        {
            std::vector<double> q(static_cast<std::size_t>(n));
            for (int i = 0; i < n; ++i)
                q[static_cast<std::size_t>(i)] = (uniform(rng) + 3.0) / 6.0;
            if (probe == 0)
                q.assign(cloud.row(1), cloud.row(1) + n);  // exactly on a row
            double best = 1e300;
            for (std::size_t r = 0; r < cloud.size(); ++r)
            {
                double sum = 0.0;
                for (int i = 0; i < n; ++i)
                    sum += (cloud.row(r)[i] - q[static_cast<std::size_t>(i)]) * (cloud.row(r)[i] - q[static_cast<std::size_t>(i)]);
                best = std::min(best, sum);
            }
            INFO("n " << n << " probe " << probe);
            CHECK(cloud.nearestDistance(q.data()) == std::sqrt(best));
        }
    }
    const learning::UnitCloud empty({}, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2));
    const double q[2] = {0.5, 0.5};
    CHECK(std::isinf(empty.nearestDistance(q)));
}

TEST_CASE("samples near a class lie around its rows at radii from the given range", "[learning]")
{
    const std::vector<std::vector<double>> rows{{1.0, 2.0, 3.0}, {1.5, 2.5, 3.5}};
    const Eigen::VectorXd lower = Eigen::Vector3d(0.0, 0.0, 0.0), width = Eigen::Vector3d(2.0, 4.0, 8.0);
    learning::PocketSampling sampling;
    sampling.count = 2000;
    sampling.minRadius = 0.01;
    sampling.maxRadius = 0.1;
    sampling.seed = 7;
    const auto near = learning::samplesNearClass(rows, lower, width, sampling);
    REQUIRE(near.size() == 2000);
    int small = 0, large = 0;
    for (const std::vector<double> &q : near)
    {
        // The unit-cube distance to the nearer row is a radius of the range.
        double best = 1e9;
        for (const std::vector<double> &r : rows)
        {
            double d2 = 0.0;
            for (int i = 0; i < 3; ++i)
                d2 += std::pow((q[static_cast<std::size_t>(i)] - r[static_cast<std::size_t>(i)]) / width(i), 2);
            best = std::min(best, std::sqrt(d2));
        }
        CHECK(best >= 0.01 - 1e-12);
        CHECK(best <= 0.1 + 1e-12);
        small += best < std::sqrt(0.01 * 0.1) ? 1 : 0;  // log-uniform: half below the geometric mean
        large += best >= std::sqrt(0.01 * 0.1) ? 1 : 0;
    }
    CHECK(std::abs(small - large) < 200);
    // Deterministic for a seed, different for another; nothing without rows or count.
    CHECK(learning::samplesNearClass(rows, lower, width, sampling) == near);
    sampling.seed = 8;
    CHECK(learning::samplesNearClass(rows, lower, width, sampling) != near);
    CHECK(learning::samplesNearClass({}, lower, width, sampling).empty());
    sampling.count = 0;
    CHECK(learning::samplesNearClass(rows, lower, width, sampling).empty());
}

TEST_CASE("the gap quantile measures the band between the free classes where it is thinnest", "[learning]")
{
    // Inner free samples on x in [0, 0.4], outer ones on x in [0.5, 1] (y = 0.5): the gaps run
    // from 0.1 (the inner samples at the band) to 0.5; a quarter of them are at most 0.2.
    std::vector<std::vector<double>> inner, outer;
    for (int k = 0; k <= 40; ++k)
        inner.push_back({0.01 * k, 0.5});
    for (int k = 0; k <= 50; ++k)
        outer.push_back({0.5 + 0.01 * k, 0.5});
    const Eigen::VectorXd lower = Eigen::Vector2d(0.0, 0.0), width = Eigen::Vector2d(1.0, 1.0);
    const learning::NearestFreeClass classes(inner, outer, lower, width);
    CHECK(std::abs(classes.gapQuantile(0.0) - 0.1) < 1e-12);
    CHECK(std::abs(classes.gapQuantile(1.0) - 0.5) < 1e-12);
    CHECK(std::abs(classes.gapQuantile(0.25) - 0.2) < 1e-12);
    const learning::NearestFreeClass noOuter(inner, {}, lower, width);
    CHECK(std::isinf(noOuter.gapQuantile(0.25)));
}

TEST_CASE("each inner-class rule picks its component: fewer milestones, less spread, or fixed", "[learning]")
{
    using learning::InnerClassRule;
    const Eigen::VectorXd lower = Eigen::VectorXd::Constant(3, -2.0), width = Eigen::VectorXd::Constant(3, 4.0);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> anywhere(-2.0, 2.0), pocket(0.9, 1.1);
    std::vector<std::vector<double>> wide, crowded;
    for (int i = 0; i < 300; ++i)
        wide.push_back({anywhere(rng), anywhere(rng), anywhere(rng)});
    for (int i = 0; i < 3000; ++i)  // ten times the milestones, in a pocket 0.05 wide in the unit cube
        crowded.push_back({pocket(rng), pocket(rng), anywhere(rng)});

    // Uniform over the cube: 1/12 per axis; the pocket: 1/12 on its free axis, (0.05)^2/12 on two.
    CHECK(std::abs(learning::unitSpread(wide, lower, width) - 0.25) < 0.03);
    const double pocketSpread = learning::unitSpread(crowded, lower, width);
    CHECK(std::abs(pocketSpread - (1.0 + 2 * 0.0025) / 12.0) < 0.01);
    CHECK(learning::unitSpread({{1.0, 1.0, 1.0}}, lower, width) == 0.0);
    CHECK(learning::unitSpread({}, lower, width) == 0.0);

    // Spread: the crowded pocket is inner, whichever side it is on.
    CHECK_FALSE(learning::startIsInner(InnerClassRule::Spread, wide, crowded, lower, width));
    CHECK(learning::startIsInner(InnerClassRule::Spread, crowded, wide, lower, width));
    // A lone goal (spread 0) is inner against any component that has spread at all.
    CHECK_FALSE(learning::startIsInner(InnerClassRule::Spread, wide, {{1.0, 1.0, 1.0}}, lower, width));
    // Equal spreads: the fewer milestones, then the start.
    CHECK(learning::startIsInner(InnerClassRule::Spread, {{0.0, 0.0, 0.0}}, {{1.0, 1.0, 1.0}}, lower, width));
    CHECK_FALSE(learning::startIsInner(InnerClassRule::Spread, {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}}, {{1.0, 1.0, 1.0}},
                                       lower, width));

    // Fewer: the count alone, ties to the start.
    CHECK(learning::startIsInner(InnerClassRule::Fewer, wide, crowded, lower, width));
    CHECK_FALSE(learning::startIsInner(InnerClassRule::Fewer, crowded, wide, lower, width));
    CHECK(learning::startIsInner(InnerClassRule::Fewer, {{0.0, 0.0, 0.0}}, {{1.0, 1.0, 1.0}}, lower, width));

    // Start and goal: fixed, whatever the components.
    for (const auto *pair : {&wide, &crowded})
    {
        const auto &other = pair == &wide ? crowded : wide;
        CHECK(learning::startIsInner(InnerClassRule::Start, *pair, other, lower, width));
        CHECK_FALSE(learning::startIsInner(InnerClassRule::Goal, *pair, other, lower, width));
    }

    // Names round-trip; anything else is no rule.
    for (const char *name : {"fewer", "spread", "start", "goal"})
    {
        const auto rule = learning::innerClassRule(name);
        REQUIRE(rule);
        CHECK(learning::innerClassRuleName(*rule) == name);
    }
    CHECK_FALSE(learning::innerClassRule("smaller"));
    CHECK_FALSE(learning::innerClassRule(""));
}
