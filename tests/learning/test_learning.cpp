// The RBF-SVM manifold and seed sampling, on the point robot's enclosed room.
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "ompl_infeas/learning/manifold_learner.h"
#include "ompl_infeas/learning/seed_sampler.h"
#include "ompl_infeas/learning/training_set.h"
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
