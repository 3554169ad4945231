// The certified level (certified-proofs issue): sphere speed bounds, facet certification, the
// level in the proof file and in verify, and the planner's proof_level.
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/cuda/facet_certifier.h"
#include "ompl_infeas/planner/free_near.h"
#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/level_retrace.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/proof/surface_facets.h"
#include "ompl_infeas/scene/ompl_setup.h"
#include "ompl_infeas/scene/scene_checker.h"
#include "ompl_infeas/scene/sphere_jacobian.h"
#include "ompl_infeas/scene/sphere_local_speed.h"
#include "ompl_infeas/scene/sphere_speed.h"
#include "certified_room_run.h"
#include "same_certification.h"
#include "temporary_file.h"
#include "test_time.h"

using namespace ompl_infeas;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    const std::string kScenes = OMPL_INFEAS_SCENE_DIR;

    proof::ValidityFunction validityOf(const scene::SceneChecker &checker)
    {
        return [&checker](const double *q) { return !checker.collides(q); };
    }

    std::vector<double> sphereCentres(const scene::Scene &s, const double *q)
    {
        const scene::SceneView<double> view = s.view();
        scene::RigidTransform<double> poses[scene::kMaxLinks];
        scene::forwardKinematics(view, q, poses);
        std::vector<double> out(3 * s.robot.spheres.size());
        for (int k = 0; k < view.sphereCount; ++k)
            scene::sphereCentre(view, poses, k, out.data() + 3 * k);
        return out;
    }
    // The point robot's world with its robot ball shrunk to robotRadius and, in place of its
    // obstacles, a ball at each of the saved proof's intersection points, of radius(e) for point e.
    template <class Radius>
    std::shared_ptr<const scene::Scene> ballsAtPoints(const proof::InfeasibilityProof &saved, double robotRadius,
                                                      Radius &&radius)
    {
        auto s = std::make_shared<scene::Scene>(scene::loadScene(kScenes + "/point2d_enclosed_goal.yaml"));
        for (auto &sphere : s->robot.spheres)
            sphere.radius = robotRadius;
        s->obstacles.clear();
        s->obstacleNames.clear();
        for (std::size_t e = 0; e < saved.edges.size(); ++e)
        {
            const Eigen::VectorXd q = saved.toConfiguration(saved.points.data() + e * 2);
            const std::vector<double> c = sphereCentres(*s, q.data());
            scene::Obstacle<double> o{};
            o.type = scene::kSphere;
            o.pose = scene::identityTransform<double>();
            std::copy(c.begin(), c.begin() + 3, o.pose.t);
            o.size[0] = radius(e);
            o.bound = o.size[0];
            s->obstacles.push_back(o);
            s->obstacleNames.push_back("ball" + std::to_string(e));
        }
        return s;
    }
    const char *const kRobotScenes[] = {"point2d_enclosed_goal.yaml", "planar3_post.yaml", "ur5_6dof_key.yaml",
                                        "packbot_5dof_key.yaml", "lwa4d_6dof_key.yaml"};

    // A scene's robot with its prismatic travel (the joint limits) and the configuration-
    // independent speed bounds of every sphere.
    struct SpeedBounds
    {
        explicit SpeedBounds(const char *file) : scene(scene::loadScene(kScenes + "/" + file))
        {
            const int n = scene.dimension();
            travel.resize(n);
            for (int i = 0; i < n; ++i)
                travel[i] = std::max(std::abs(scene.robot.lower[i]), std::abs(scene.robot.upper[i]));
            const scene::SceneView<double> view = scene.view();
            global.assign(scene.robot.spheres.size(), std::vector<double>(n));
            for (int k = 0; k < view.sphereCount; ++k)
                scene::sphereSpeedBounds(view, k, travel.data(), n, global[k].data());
        }
        scene::Scene scene;
        std::vector<double> travel;
        std::vector<std::vector<double>> global;
    };

    // Runs f(bounds, scene, dimension, view) for each shipped robot, named in failures.
    template <class F>
    void forEachRobot(F &&f)
    {
        for (const char *file : kRobotScenes)
        {
            INFO(file);
            const SpeedBounds bounds(file);
            f(bounds, bounds.scene, bounds.scene.dimension(), bounds.scene.view(), std::string(file));
        }
    }

    // A random straight motion from w to q within the joint limits, of about step times each
    // range; trial picks the step, cycling through whole ranges, 10% and 1% of them.
    struct RandomMotion
    {
        RandomMotion(const scene::Scene &s, std::mt19937 &rng, int trial)
          : step(trial % 3 == 0 ? 1.0 : trial % 3 == 1 ? 0.1 : 0.01)
        {
            std::uniform_real_distribution<double> unit(0.0, 1.0);
            for (int i = 0; i < s.dimension(); ++i)
            {
                const double width = s.robot.upper[i] - s.robot.lower[i];
                w.push_back(s.robot.lower[i] + unit(rng) * width);
                q.push_back(std::clamp(w[i] + step * (unit(rng) - 0.5) * width, s.robot.lower[i], s.robot.upper[i]));
            }
        }
        double step;
        std::vector<double> w, q;
    };

    double centreCoordinate(const scene::SceneView<double> &view, const double *q, int k, int r)
    {
        scene::RigidTransform<double> poses[scene::kMaxLinks];
        scene::forwardKinematics(view, q, poses);
        double c[3];
        scene::sphereCentre(view, poses, k, c);
        return c[r];
    }

    // Sphere k's Jacobian at w (each column checked against a central difference when asked),
    // and the motion from w to q, d = q - w: requires that c(q) is within the rest bound of
    // c(w) + J d (K from sphereCurvatureBounds) and returns {that distance, the bound}.
    std::pair<double, double> firstOrderRest(const scene::SceneView<double> &view, int k, int n, const double *K,
                                             const std::vector<double> &w, const std::vector<double> &q,
                                             bool differences)
    {
        scene::RigidTransform<double> poses[scene::kMaxLinks];
        scene::forwardKinematics(view, w.data(), poses);
        std::vector<double> J(3 * static_cast<std::size_t>(n)), d(n);
        scene::sphereJacobian(view, poses, k, n, J.data());
        if (differences)
            for (int i = 0; i < n; ++i)
            {
                const double h = 1e-6;
                std::vector<double> up = w, down = w;
                up[i] += h;
                down[i] -= h;
                for (int r = 0; r < 3; ++r)
                    REQUIRE(std::abs(J[3 * i + r] - (centreCoordinate(view, up.data(), k, r) -
                                                     centreCoordinate(view, down.data(), k, r)) / (2 * h)) < 1e-6);
            }
        for (int i = 0; i < n; ++i)
            d[i] = q[i] - w[i];
        double off = 0.0, rest = 0.0;
        for (int r = 0; r < 3; ++r)
        {
            double linear = centreCoordinate(view, w.data(), k, r);
            for (int i = 0; i < n; ++i)
                linear += J[3 * i + r] * d[i];
            const double moved = centreCoordinate(view, q.data(), k, r);
            off += (moved - linear) * (moved - linear);
        }
        off = std::sqrt(off);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                rest += 0.5 * K[static_cast<std::size_t>(i) * n + j] * std::abs(d[i]) * std::abs(d[j]);
        REQUIRE(off <= rest + 1e-12);
        return {off, rest};
    }
}  // namespace

TEST_CASE("sphere speed bounds hold for random configuration pairs of every robot", "[proof][certified]")
{
    forEachRobot([](const SpeedBounds &bounds, const scene::Scene &s, const int n,
                    const scene::SceneView<double> view, const std::string &) {
        const std::vector<std::vector<double>> &speeds = bounds.global;
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        double tightest = 0.0;  // the largest ratio of a move to its bound: the bound is not vacuous
        for (int trial = 0; trial < 2000; ++trial)
        {
            std::vector<double> q(n), r(n);
            const double step = trial % 2 == 0 ? 1.0 : 0.01;  // far pairs and near pairs
            for (int i = 0; i < n; ++i)
            {
                const double w = s.robot.upper[i] - s.robot.lower[i];
                q[i] = s.robot.lower[i] + unit(rng) * w;
                r[i] = std::clamp(q[i] + step * (unit(rng) - 0.5) * w, s.robot.lower[i], s.robot.upper[i]);
            }
            const std::vector<double> a = sphereCentres(s, q.data()), b = sphereCentres(s, r.data());
            for (int k = 0; k < view.sphereCount; ++k)
            {
                const double moved = std::hypot(a[3 * k] - b[3 * k], a[3 * k + 1] - b[3 * k + 1], a[3 * k + 2] - b[3 * k + 2]);
                double bound = 0.0;
                for (int i = 0; i < n; ++i)
                    bound += speeds[k][i] * std::abs(q[i] - r[i]);
                REQUIRE(moved <= bound + 1e-12);
                if (bound > 0.0)
                    tightest = std::max(tightest, moved / bound);
            }
        }
        CHECK(tightest > 0.3);
    });
}

TEST_CASE("local sphere speed bounds hold for random motions of every robot, and are tighter near w",
          "[proof][certified]")
{
    forEachRobot([](const SpeedBounds &bounds, const scene::Scene &s, const int n,
                    const scene::SceneView<double> view, const std::string &file) {
        const std::vector<double> &travel = bounds.travel;
        const std::vector<std::vector<double>> &global = bounds.global;
        std::mt19937 rng(11);
        double localSum = 0.0, globalSum = 0.0, tightest = 0.0;
        for (int trial = 0; trial < 3000; ++trial)
        {
            const RandomMotion motion(s, rng, trial);
            const std::vector<double> &w = motion.w, &q = motion.q;
            const double step = motion.step;
            scene::RigidTransform<double> poses[scene::kMaxLinks];
            scene::forwardKinematics(view, w.data(), poses);
            const std::vector<double> a = sphereCentres(s, w.data()), b = sphereCentres(s, q.data());
            scene::RigidTransform<double> posesAtQ[scene::kMaxLinks];
            scene::forwardKinematics(view, q.data(), posesAtQ);
            std::vector<double> first(n), second(static_cast<std::size_t>(n) * n), firstAtQ(n), secondAtQ(second);
            for (int k = 0; k < view.sphereCount; ++k)
            {
                scene::sphereLocalSpeeds(view, poses, k, travel.data(), n, first.data(), second.data());
                // The lemma the bound integrates: a speed changes at most by second's terms.
                scene::sphereLocalSpeeds(view, posesAtQ, k, travel.data(), n, firstAtQ.data(), secondAtQ.data());
                for (int i = 0; i < n; ++i)
                {
                    double change = 0.0;
                    for (int j = 0; j < n; ++j)
                        change += second[static_cast<std::size_t>(i) * n + j] * std::abs(q[j] - w[j]);
                    REQUIRE(std::abs(firstAtQ[i] - first[i]) <= change + 1e-12);
                }
                double local = 0.0, bound = 0.0;
                for (int i = 0; i < n; ++i)
                {
                    const double di = std::abs(q[i] - w[i]);
                    local += first[i] * di;
                    bound += global[k][i] * di;
                    for (int j = 0; j < n; ++j)
                        local += 0.5 * second[static_cast<std::size_t>(i) * n + j] * di * std::abs(q[j] - w[j]);
                    CHECK(first[i] <= global[k][i] + 1e-12);  // a speed at w never exceeds the bound
                }
                const double moved = std::hypot(a[3 * k] - b[3 * k], a[3 * k + 1] - b[3 * k + 1], a[3 * k + 2] - b[3 * k + 2]);
                REQUIRE(moved <= local + 1e-12);
                if (local > 1e-9)  // a sphere on an axis moves by rounding only
                    tightest = std::max(tightest, moved / local);
                if (step == 0.01)
                {
                    localSum += local;
                    globalSum += bound;
                }
            }
        }
        CHECK(tightest > 0.5);
        // The point robot's spheres move at unit speed either way; every arm gains near w
        // (2026-12-17: 0.82 of the global bound for the planar arm, 0.50-0.57 for the others).
        if (file != "point2d_enclosed_goal.yaml")
            CHECK(localSum < 0.9 * globalSum);
        else
            CHECK(localSum <= globalSum * (1.0 + 1e-12));
    });
}

TEST_CASE("sphere Jacobians match finite differences, and their second-order rest holds for random motions",
          "[proof][certified]")
{
    forEachRobot([](const SpeedBounds &bounds, const scene::Scene &s, const int n,
                    const scene::SceneView<double> view, const std::string &file) {
        std::mt19937 rng(13);
        std::vector<std::vector<double>> curvature(view.sphereCount, std::vector<double>(static_cast<std::size_t>(n) * n));
        for (int k = 0; k < view.sphereCount; ++k)
            scene::sphereCurvatureBounds(view, k, bounds.travel.data(), n, curvature[k].data());
        double tightest = 0.0, restSum = 0.0, speedSum = 0.0;
        for (int trial = 0; trial < 3000; ++trial)
        {
            const RandomMotion motion(s, rng, trial);
            const std::vector<double> &w = motion.w, &q = motion.q;
            for (int k = 0; k < view.sphereCount; ++k)
            {
                const auto [off, rest] = firstOrderRest(view, k, n, curvature[k].data(), w, q, trial < 200);
                if (rest > 1e-9)
                    tightest = std::max(tightest, off / rest);
                double speed = 0.0;
                for (int i = 0; i < n; ++i)
                    speed += bounds.global[k][i] * std::abs(q[i] - w[i]);
                if (motion.step == 0.01)
                {
                    restSum += rest;
                    speedSum += speed;
                }
            }
        }
        // The point robot translates: no rest at all. For the arms the bound is met almost
        // exactly by some motion (2026-12-18: 0.996-1.0), and on motions of 1% of the ranges it
        // is 1.3-2.7% of the speed bound: what certification gains.
        if (file == "point2d_enclosed_goal.yaml")
        {
            CHECK(restSum == 0.0);
        }
        else
        {
            CHECK(tightest > 0.5);
            CHECK(restSum < 0.05 * speedSum);
        }
    });
}

TEST_CASE("the Jacobian rest bound holds on a chain that mixes prismatic and revolute joints",
          "[proof][certified]")
{
    // No shipped robot mixes the two, so this chain is built here: revolute z, prismatic x,
    // revolute y, prismatic z, revolute x, with tilted axes and offset origins, and a sphere on
    // each link. Prismatic variables stay in [-0.5, 0.5], revolute ones in [-pi, pi].
    const int n = 5;
    const int types[n] = {scene::kRevolute, scene::kPrismatic, scene::kRevolute, scene::kPrismatic, scene::kRevolute};
    const double axes[n][3] = {{0, 0, 1}, {1, 0, 0}, {0, 0.6, 0.8}, {0, 0, 1}, {0.8, 0.6, 0}};
    const double offsets[n][3] = {{0, 0, 0.3}, {0.2, 0.1, 0}, {0.4, 0, 0.1}, {0, 0.25, 0}, {0.3, -0.1, 0.2}};
    std::vector<scene::ChainLink<double>> links(n);
    std::vector<scene::RobotSphere<double>> spheres(n);
    for (int l = 0; l < n; ++l)
    {
        links[l] = scene::ChainLink<double>{l - 1, types[l], l, 0.0, scene::identityTransform<double>(), {}};
        std::copy(offsets[l], offsets[l] + 3, links[l].origin.t);
        std::copy(axes[l], axes[l] + 3, links[l].axis);
        spheres[l] = scene::RobotSphere<double>{l, {0.1 * l, 0.05, -0.02 * l}, 0.05};
    }
    scene::SceneView<double> view{};
    view.base = scene::identityTransform<double>();
    view.links = links.data();
    view.linkCount = n;
    view.spheres = spheres.data();
    view.sphereCount = n;
    double lower[n], upper[n], travel[n];
    for (int i = 0; i < n; ++i)
    {
        upper[i] = types[i] == scene::kPrismatic ? 0.5 : M_PI;
        lower[i] = -upper[i];
        travel[i] = upper[i];
    }
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double tightest = 0.0;
    for (int trial = 0; trial < 3000; ++trial)
    {
        const double step = trial % 3 == 0 ? 1.0 : trial % 3 == 1 ? 0.1 : 0.01;
        std::vector<double> w(n), q(n);
        for (int i = 0; i < n; ++i)
        {
            w[i] = lower[i] + unit(rng) * (upper[i] - lower[i]);
            q[i] = std::clamp(w[i] + step * (unit(rng) - 0.5) * (upper[i] - lower[i]), lower[i], upper[i]);
        }
        for (int k = 0; k < n; ++k)
        {
            double K[n * n];
            scene::sphereCurvatureBounds(view, k, travel, n, K);
            const auto [off, rest] = firstOrderRest(view, k, n, K, w, q, trial < 100);
            if (rest > 1e-9)
                tightest = std::max(tightest, off / rest);
        }
    }
    CHECK(tightest > 0.3);
}

TEST_CASE("a surface whose facets pass through free space between their vertices passes vertices, fails certified",
          "[proof][certified]")
{
    // The saved paper-level proof of the enclosed goal, and a world built so that exactly its
    // intersection points collide: a tiny obstacle ball at each, a tiny robot ball.
    const proof::InfeasibilityProof saved = proof::loadProof(OMPL_INFEAS_TEST_PROOF);
    CHECK(saved.level == "vertices");  // a version 1 file
    const auto crafted = ballsAtPoints(saved, 1e-4, [](std::size_t) { return 1e-4; });
    const scene::SceneChecker checker(crafted);
    const proof::CertificationModel model = proof::certificationModel(*crafted);

    const proof::ProofVerdict plain = proof::verifyProof(saved, validityOf(checker));
    CHECK(plain.valid);
    CHECK(plain.level == "vertices");
    const proof::ProofVerdict checked = proof::verifyProof(saved, validityOf(checker), model, {});
    CHECK(checked.valid);
    CHECK(checked.level == "vertices");
    CHECK(checked.facets > 0);
    CHECK(checked.facetsCertified < checked.facets);
    const proof::FacetCertification c = proof::certifyFacets(saved, model);
    CHECK(c.freeFacets > 0);
    REQUIRE_FALSE(c.freeExamples.empty());
    CHECK_FALSE(checker.collides(c.freeExamples.front().data()));  // really free

    // Claiming certified for it is refused, with the model and without.
    proof::InfeasibilityProof claim = saved;
    claim.level = "certified";
    const proof::ProofVerdict refused = proof::verifyProof(claim, validityOf(checker), model, {});
    CHECK_FALSE(refused.valid);
    REQUIRE_FALSE(refused.reasons.empty());
    CHECK_THAT(refused.reasons.back(), Catch::Matchers::ContainsSubstring("claims level certified"));
    CHECK_FALSE(proof::verifyProof(claim, validityOf(checker)).valid);
}

TEST_CASE("the real walls: the saved proof's corner facets pass through free space, the rest are certified",
          "[proof][certified]")
{
    const proof::InfeasibilityProof saved = proof::loadProof(OMPL_INFEAS_TEST_PROOF);
    const auto s = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/point2d_enclosed_goal.yaml"));
    const scene::SceneChecker checker(s);
    const proof::FacetCertification c = proof::certifyFacets(saved, proof::certificationModel(*s));
    CHECK(c.facets >= saved.edges.size() / 2);
    CHECK(c.freeFacets > 0);
    CHECK(c.certified + c.freeFacets + c.uncertified == c.facets);
    for (const Eigen::VectorXd &q : c.freeExamples)
        CHECK_FALSE(checker.collides(q.data()));
    // The point robot's spheres translate with it, so the first-order test is exact (no rest):
    // it must find the same facets free and certify the same others, in fewer pieces.
    proof::CertificationOptions speedsOnly;
    speedsOnly.firstOrder = false;
    const proof::FacetCertification plain = proof::certifyFacets(saved, proof::certificationModel(*s), speedsOnly);
    CHECK(plain.facets == c.facets);
    CHECK(plain.certified == c.certified);
    CHECK(plain.freeFacets == c.freeFacets);
    CHECK(c.pieces < plain.pieces);
}

TEST_CASE("seams: several pairs together certify a facet no single pair covers, never one with a free point",
          "[proof][certified]")
{
    // The saved proof's surface (a closed curve of segments, one per facet) and a world of balls,
    // one at each intersection point, each radius rho: the segments' ends are covered by their
    // own balls, their middles only by the two balls' union, when rho is large enough.
    const proof::InfeasibilityProof saved = proof::loadProof(OMPL_INFEAS_TEST_PROOF);
    REQUIRE(saved.dimension == 2);
    const manifold::RbfFunction f = saved.function();
    const coxeter::LatticeMap<2> map = saved.triangulation().latticeMap<2>();
    proof::SurfaceFacets<2> walk(saved, f, map);
    std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> segments;
    for (std::size_t e = 0; e < saved.edges.size(); ++e)
        walk.forEachOwned(e, [&](const proof::SimplexValues<2> &simplex) {
            double points[proof::kMaxSurfacePoints<2>][2];
            REQUIRE(proof::surfacePoints<2>(simplex, points) == 2);
            segments.emplace_back(saved.toConfiguration(points[0]), saved.toConfiguration(points[1]));
        });
    REQUIRE(segments.size() >= saved.edges.size() / 2);
    // The point robot translates: its sphere's centre is its configuration (z = 0), so distances
    // along a segment are distances in the world.
    double longest = 0.0;
    for (const auto &[p, q] : segments)
        longest = std::max(longest, (p - q).norm());
    // uneven: radii rho times 0.4-1.6, so a gap between two balls can miss the segment's middle.
    auto world = [&](double rho, bool uneven) {
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> scale(0.4, 1.6);
        return ballsAtPoints(saved, 1e-6, [&](std::size_t) { return uneven ? rho * scale(rng) : rho; });
    };
    // Points evenly along every segment: the free ones are holes whatever certification says.
    auto freeOnSurface = [&](const scene::SceneChecker &checker) {
        std::size_t free = 0;
        for (const auto &[p, q] : segments)
            for (int i = 0; i < 64; ++i)
            {
                const Eigen::VectorXd x = p + (q - p) * ((i + 0.5) / 64.0);
                free += checker.collides(x.data()) ? 0 : 1;
            }
        return free;
    };

    SECTION("one piece a facet: the union covers what no single ball does")
    {
        const auto s = world(0.6 * longest, false);
        const scene::SceneChecker checker(s);
        REQUIRE(freeOnSurface(checker) == 0);
        const proof::CertificationModel model = proof::certificationModel(*s);
        proof::CertificationOptions single;
        single.maxDepth = 0;
        single.multiPair = false;
        proof::CertificationOptions several = single;
        several.multiPair = true;
        const proof::FacetCertification alone = proof::certifyFacets(saved, model, single);
        const proof::FacetCertification together = proof::certifyFacets(saved, model, several);
        CHECK(alone.facets == segments.size());
        CHECK(alone.certified < alone.facets);
        CHECK(alone.freeFacets == 0);
        CHECK(together.complete());
        CHECK(together.pieces == together.facets);
    }
    // One ball alone covers half a segment: with one piece a facet and no pairs, none is
    // certified alone; the retries below are what certify them.
    auto tightOptions = []() {
        proof::CertificationOptions tight;
        tight.multiPair = false;
        tight.maxPiecesPerFacet = 1;
        tight.retryFacets = 0;
        return tight;
    };
    SECTION("the last few facets without a witness are retried with a larger budget, only when few")
    {
        const auto s = world(0.6 * longest, false);
        const proof::CertificationModel model = proof::certificationModel(*s);
        const proof::CertificationOptions tight = tightOptions();
        const proof::FacetCertification first = proof::certifyFacets(saved, model, tight);
        REQUIRE(first.freeFacets == 0);
        REQUIRE(first.uncertified > 1);
        REQUIRE(first.uncertifiedExamples.size() > 0);
        proof::CertificationOptions retried = tight;
        retried.retryFacets = first.uncertified;
        retried.retryPiecesPerFacet = 64;
        const proof::FacetCertification second = proof::certifyFacets(saved, model, retried);
        CHECK(second.complete());
        CHECK(second.uncertifiedExamples.empty());
        CHECK(second.pieces > first.pieces);
        for (unsigned threads : {1u, 2u})
        {
            proof::CertificationOptions tooMany = tight;
            tooMany.threads = threads;
            tooMany.retryFacets = first.uncertified - 1;  // one more than that: no retry at all
            tooMany.retryPiecesPerFacet = 64;
            const proof::FacetCertification third = proof::certifyFacets(saved, model, tooMany);
            CHECK(third.uncertified == first.uncertified);
            CHECK(third.certified == first.certified);
        }
    }
    SECTION("verify retries as many facets as certify may, whatever its options ask")
    {
        // certify --retry-facets T certifies a proof whose first pass leaves T facets without a
        // witness; a verify that retried fewer would refuse it (as one refused the Schunk key's).
        const auto s = world(0.6 * longest, false);
        const scene::SceneChecker checker(s);
        const proof::CertificationModel model = proof::certificationModel(*s);
        proof::CertificationOptions tight = tightOptions();  // no retry asked for
        tight.retryPiecesPerFacet = 64;
        const proof::FacetCertification first = proof::certifyFacets(saved, model, tight);
        REQUIRE(first.freeFacets == 0);
        REQUIRE(first.uncertified > 1);
        REQUIRE(first.uncertified <= proof::kMostRetryFacets);
        proof::CertificationOptions asCertify = tight;
        asCertify.retryFacets = first.uncertified;
        REQUIRE(proof::certifyFacets(saved, model, asCertify).complete());
        proof::InfeasibilityProof claim = saved;
        claim.level = "certified";
        tight.maxFailures = 1;  // and an examination that would stop at the first failure
        const proof::ProofVerdict v = proof::verifyProof(claim, validityOf(checker), model, tight);
        CHECK(v.valid);
        CHECK(v.level == "certified");
        CHECK(v.facetsCertified == first.facets);
    }
    SECTION("facets with a free point do not keep the others from their retry, and stay free")
    {
        // Every fifth ball taken far away: where its neighbours do not reach, its point is free,
        // and so are the facets that end there (found at once, whatever the budget).
        auto moved = std::make_shared<scene::Scene>(*ballsAtPoints(saved, 1e-6, [&](std::size_t) { return 0.6 * longest; }));
        for (std::size_t e = 0; e < moved->obstacles.size(); e += 5)
            moved->obstacles[e].pose.t[0] += 100.0;
        const std::shared_ptr<const scene::Scene> s = moved;
        const scene::SceneChecker checker(s);
        const proof::CertificationModel model = proof::certificationModel(*s);
        const proof::CertificationOptions tight = tightOptions();
        const proof::FacetCertification first = proof::certifyFacets(saved, model, tight);
        REQUIRE(first.freeFacets > 0);
        REQUIRE(first.uncertified > 1);
        proof::CertificationOptions retried = tight;
        retried.retryFacets = first.uncertified;
        retried.retryPiecesPerFacet = 64;
        retried.threads = 1;
        const proof::FacetCertification second = proof::certifyFacets(saved, model, retried);
        CHECK(second.facets == first.facets);
        CHECK(second.uncertified < first.uncertified);
        CHECK(second.certified > first.certified);
        CHECK(second.freeFacets >= first.freeFacets);
        CHECK(second.certified + second.freeFacets + second.uncertified == second.facets);
        CHECK(second.uncertifiedExamples.size() == std::min(second.uncertified, retried.examples));
        REQUIRE_FALSE(second.freeExamples.empty());
        for (const Eigen::VectorXd &q : second.freeExamples)
            CHECK_FALSE(checker.collides(q.data()));
        // The retry's workers take facets as they come; its counts and examples are one
        // worker's all the same.
        for (unsigned threads : {2u, 3u})
        {
            retried.threads = threads;
            test_support::requireSameCertification(proof::certifyFacets(saved, model, retried), second, true);
        }
    }
    SECTION("uneven balls, every size: certified only when no point of the surface is free")
    {
        int complete = 0, incomplete = 0;
        for (double ratio = 0.2; ratio < 1.21; ratio += 0.025)
        {
            INFO("rho / longest segment " << ratio);
            const auto s = world(ratio * longest, true);
            const scene::SceneChecker checker(s);
            const proof::FacetCertification c = proof::certifyFacets(saved, proof::certificationModel(*s));
            const std::size_t free = freeOnSurface(checker);
            if (c.complete())
            {
                CHECK(free == 0);
                ++complete;
            }
            else
                ++incomplete;
            if (free > 0)
                CHECK(c.freeFacets > 0);
            for (const Eigen::VectorXd &q : c.freeExamples)
                CHECK_FALSE(checker.collides(q.data()));
        }
        CHECK(complete > 0);
        CHECK(incomplete > 0);
    }
}

using test_support::requireSameCertification;

TEST_CASE("examined in batches first, the facets are certified exactly as by the CPU alone", "[proof][certified]")
{
    // The device's examinations run on the host (proof::hostFacetExaminer, hostEdgeExaminer) in
    // place of the GPU: the batching, the device's own enumeration of each edge's facets, the
    // fixed stack and the hand-back of what it does not certify must leave every count and
    // example as the CPU's own walk has them.
    const proof::InfeasibilityProof saved = proof::loadProof(OMPL_INFEAS_TEST_PROOF);
    const auto real = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/point2d_enclosed_goal.yaml"));
    const auto tiny = ballsAtPoints(saved, 1e-4, [](std::size_t) { return 1e-4; });  // free between the points
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> scale(0.4, 1.6);
    const auto seams = ballsAtPoints(saved, 1e-6, [&](std::size_t) { return 0.02 * scale(rng); });
    proof::CertificationOptions plain, speedsOnly, tight, stopping, deep;
    speedsOnly.firstOrder = false;
    tight.maxPiecesPerFacet = 3;
    stopping.maxFailures = 5;
    deep.maxDepth = 40;  // deeper than the examination's fixed stack
    int batched = 0;
    for (const auto &s : {real, tiny, seams})
        for (const proof::CertificationOptions &base : {plain, speedsOnly, tight, stopping, deep})
            for (const unsigned threads : {1u, 2u})
            {
                proof::CertificationOptions cpu = base;
                cpu.threads = threads;
                const proof::CertificationModel model = proof::certificationModel(*s);
                const proof::FacetCertification alone = proof::certifyFacets(saved, model, cpu);
                for (const std::size_t batch : {std::size_t{1}, std::size_t{5}, std::size_t{4096}})
                {
                    INFO("threads " << threads << ", batches of " << batch);
                    proof::CertificationOptions examined = cpu;
                    examined.batchFacets = batch;
                    std::size_t calls = 0;
                    examined.batchExaminer = [&calls](const proof::CertificationTables &tables) {
                        const proof::FacetBatchExaminer host = proof::hostFacetExaminer(tables);
                        return [host, &calls](const double *simplices, std::size_t count, proof::FacetPrecheck *out) {
                            ++calls;
                            host(simplices, count, out);
                        };
                    };
                    const proof::FacetCertification c = proof::certifyFacets(saved, model, examined);
                    CHECK(calls > 0);
                    // A stopped one too: it stops at the first maxFailures failures in edge order.
                    requireSameCertification(c, alone, true);
                    // Whole edges examined there (enumeration included), the facets of the rest walked here.
                    proof::CertificationOptions edges = examined;
                    edges.batchEdges = batch;
                    std::size_t edgeCalls = 0;
                    edges.edgeExaminer = [&edgeCalls](const proof::CertificationTables &tables,
                                                      const proof::SurfaceTables &surface) {
                        const proof::EdgeBatchExaminer host = proof::hostEdgeExaminer(tables, surface);
                        return [host, &edgeCalls](std::size_t first, std::size_t count, std::size_t stride,
                                                  proof::EdgePrecheck *out) {
                            ++edgeCalls;
                            host(first, count, stride, out);
                        };
                    };
                    const std::size_t facetCallsBefore = calls;
                    const proof::FacetCertification byEdges = proof::certifyFacets(saved, model, edges);
                    CHECK(edgeCalls > 0);
                    CHECK(calls == facetCallsBefore);  // the facet examiner is not made beside it
                    requireSameCertification(byEdges, alone, true);
                    ++batched;
                }
            }
    CHECK(batched == 90);
}

TEST_CASE("a device busy with one run of edges leaves the next to the CPU's workers: the same certification",
          "[proof][certified]")
{
    // The saved proof traced again four times finer: enough edges for several workers' runs.
    const proof::InfeasibilityProof finer =
        proof::traceOnFinerLattice(proof::loadProof(OMPL_INFEAS_TEST_PROOF), 4.0);
    REQUIRE(finer.edges.size() >= 4 * 64);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> scale(0.4, 1.6);
    // Balls at the points, with seams between them: certified, free and uncertified facets.
    const auto seams = ballsAtPoints(finer, 1e-6, [&](std::size_t) { return 0.003 * scale(rng); });
    const proof::CertificationModel model = proof::certificationModel(*seams);
    proof::CertificationOptions one;
    one.threads = 1;
    one.examples = 1000;
    const proof::FacetCertification alone = proof::certifyFacets(finer, model, one);
    REQUIRE(alone.facets > 0);
    REQUIRE(alone.facetsOnDevice == 0);
    REQUIRE(alone.certified > 0);
    REQUIRE(alone.certified < alone.facets);
    // Stopped after half of the failures: the first half in edge order, however the edges were
    // shared (before 2026-12-24 the threads' race chose which).
    const std::size_t failures = alone.freeFacets + alone.uncertified;
    INFO(failures << " failures of " << alone.facets << " facets");
    REQUIRE(failures >= 3);
    proof::CertificationOptions oneStopping = one;
    oneStopping.maxFailures = failures / 2;
    const proof::FacetCertification aloneStopped = proof::certifyFacets(finer, model, oneStopping);
    REQUIRE(aloneStopped.stopped);
    REQUIRE(aloneStopped.facets < alone.facets);
    CHECK(aloneStopped.freeFacets + aloneStopped.uncertified >= oneStopping.maxFailures);
    for (const unsigned threads : {2u, 4u})
    {
        INFO(threads << " threads on the CPU alone, stopped");
        proof::CertificationOptions cpu = oneStopping;
        cpu.threads = threads;
        requireSameCertification(proof::certifyFacets(finer, model, cpu), aloneStopped, true);
    }
    for (const unsigned threads : {2u, 4u})
        for (const bool byEdges : {true, false})
            for (const bool stopping : {false, true})
            {
                INFO(threads << " threads, " << (byEdges ? "edges" : "facets") << " examined on the slow device"
                             << (stopping ? ", stopped" : ""));
                proof::CertificationOptions shared = stopping ? oneStopping : one;
                shared.threads = threads;
                shared.batchEdges = 16;
                shared.batchFacets = 8;
                std::atomic<int> busy{0}, overlapping{0};
                std::atomic<std::size_t> given{0};  // edges or facets handed to the device
                // A device slower than the CPU: each call sleeps, and two never overlap.
                const auto slowly = [&busy, &overlapping, &given](std::size_t count, auto &&examine) {
                    if (++busy > 1)
                        ++overlapping;
                    given += count;
                    std::this_thread::sleep_for(std::chrono::milliseconds(5));
                    examine();
                    --busy;
                };
                if (byEdges)
                    shared.edgeExaminer = [&slowly](const proof::CertificationTables &tables,
                                                    const proof::SurfaceTables &surface) {
                        const proof::EdgeBatchExaminer host = proof::hostEdgeExaminer(tables, surface, 1);
                        return [host, &slowly](std::size_t first, std::size_t count, std::size_t stride,
                                               proof::EdgePrecheck *out) {
                            slowly(count, [&] { host(first, count, stride, out); });
                        };
                    };
                else
                    shared.batchExaminer = [&slowly](const proof::CertificationTables &tables) {
                        const proof::FacetBatchExaminer host = proof::hostFacetExaminer(tables, 1);
                        return [host, &slowly](const double *simplices, std::size_t count, proof::FacetPrecheck *out) {
                            slowly(count, [&] { host(simplices, count, out); });
                        };
                    };
                const proof::FacetCertification c = proof::certifyFacets(finer, model, shared);
                requireSameCertification(c, stopping ? aloneStopped : alone, true);
                CHECK(overlapping == 0);
                // Both did some: the device certified facets, and while it slept the CPU's workers
                // took runs of their own, never handed to it.
                CHECK(c.facetsOnDevice > 0);
                CHECK(given > 0);
                CHECK(given < (byEdges ? finer.edges.size() : alone.facets));
            }
}

TEST_CASE("a fixed stack too shallow hands a facet back: never a verdict or count unlike the CPU's",
          "[proof][certified]")
{
    const proof::InfeasibilityProof saved = proof::loadProof(OMPL_INFEAS_TEST_PROOF);
    const manifold::RbfFunction f = saved.function();
    const coxeter::LatticeMap<2> map = saved.triangulation().latticeMap<2>();
    std::size_t handedBack = 0, same = 0;
    // Balls that leave the segments' middles free (bisected deep) and balls that cover them.
    for (const double radius : {1e-4, 2e-3, 2e-2})
    {
        const auto s = ballsAtPoints(saved, 1e-4, [radius](std::size_t) { return radius; });
        // Speed bounds only: the point robot's first-order test is exact and never bisects.
        proof::CertificationOptions speedsOnly;
        speedsOnly.firstOrder = false;
        const proof::CertificationTables tables =
            proof::certificationTables(saved, proof::certificationModel(*s), speedsOnly);
        const proof::PieceGeometry<2> g = proof::pieceGeometry<2>(tables);
        proof::SurfaceFacets<2> walk(saved, f, map);
        for (std::size_t e = 0; e < saved.edges.size(); ++e)
            walk.forEachOwned(e, [&](const proof::SimplexValues<2> &simplex) {
            proof::GrowingPieceStack<2> growing;
            proof::FacetOutcome<2> full{};
            proof::walkFacet(g, tables.settings, simplex, growing, full);
            REQUIRE(full.verdict != proof::FacetVerdict::Overflow);
            proof::FixedPieceStack<2, 2> shallow;
            proof::FacetOutcome<2> bounded{};
            proof::walkFacet(g, tables.settings, simplex, shallow, bounded);
            if (bounded.verdict == proof::FacetVerdict::Overflow)
            {
                ++handedBack;
                return;
            }
            // What the shallow walk decided, it decided as the full one, piece for piece.
            CHECK(bounded.verdict == full.verdict);
            CHECK(bounded.pieces == full.pieces);
            CHECK(bounded.outside == full.outside);
            CHECK(bounded.deepest == full.deepest);
            ++same;
        });
    }
    CHECK(handedBack > 0);
    CHECK(same > 0);
}

TEST_CASE("an examiner that cannot be made or that fails leaves the certification to the CPU", "[proof][certified]")
{
    const proof::InfeasibilityProof saved = proof::loadProof(OMPL_INFEAS_TEST_PROOF);
    const auto s = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/point2d_enclosed_goal.yaml"));
    const proof::CertificationModel model = proof::certificationModel(*s);
    proof::CertificationOptions cpu;
    cpu.threads = 1;
    const proof::FacetCertification alone = proof::certifyFacets(saved, model, cpu);

    proof::CertificationOptions unmade = cpu;
    unmade.batchExaminer = [](const proof::CertificationTables &) -> proof::FacetBatchExaminer {
        throw std::runtime_error("no device");
    };
    requireSameCertification(proof::certifyFacets(saved, model, unmade), alone, true);

    proof::CertificationOptions failing = cpu;
    failing.batchFacets = 3;
    std::size_t calls = 0;
    failing.batchExaminer = [&calls](const proof::CertificationTables &tables) {
        const proof::FacetBatchExaminer host = proof::hostFacetExaminer(tables);
        return [host, &calls](const double *simplices, std::size_t count, proof::FacetPrecheck *out) {
            if (++calls == 2)
                throw std::runtime_error("the device went away");
            host(simplices, count, out);
        };
    };
    requireSameCertification(proof::certifyFacets(saved, model, failing), alone, true);
    CHECK(calls == 2);  // not called again after it threw

    // The CUDA backend's own examiner: on a machine without a usable device it cannot be made.
    proof::CertificationOptions device = cpu;
    device.batchExaminer = cuda::deviceFacetExaminer(cuda::available() ? 0 : 7);
    requireSameCertification(proof::certifyFacets(saved, model, device), alone, true);
}

TEST_CASE("which certification left less to mend: complete before stopped, then counts, or shares when stopped",
          "[proof][certified]")
{
    auto certification = [](std::size_t facets, std::size_t free, std::size_t uncertified, bool stopped) {
        proof::FacetCertification c;
        c.facets = facets;
        c.freeFacets = free;
        c.uncertified = uncertified;
        c.certified = facets - free - uncertified;
        c.stopped = stopped;
        return c;
    };
    const proof::FacetCertification whole54 = certification(37'900'000, 46, 8, false);
    const proof::FacetCertification whole100 = certification(47'000'000, 72, 28, false);
    // Two stopped at 256 failures: the one that got further before the 256th failed less of its surface.
    const proof::FacetCertification stoppedLate = certification(289'706'497, 97, 163, true);
    const proof::FacetCertification stoppedEarly = certification(55'113'807, 121, 136, true);
    CHECK(proof::fewerFailures(whole54, whole100));
    CHECK_FALSE(proof::fewerFailures(whole100, whole54));
    CHECK(proof::fewerFailures(whole100, stoppedLate));
    CHECK_FALSE(proof::fewerFailures(stoppedLate, whole100));
    CHECK(proof::fewerFailures(stoppedLate, stoppedEarly));
    CHECK_FALSE(proof::fewerFailures(stoppedEarly, stoppedLate));
    CHECK_FALSE(proof::fewerFailures(stoppedEarly, stoppedEarly));
    // One stopped before any facet (by the termination condition) says nothing either way.
    const proof::FacetCertification none = certification(0, 0, 0, true);
    CHECK_FALSE(proof::fewerFailures(none, stoppedEarly));
    CHECK_FALSE(proof::fewerFailures(stoppedEarly, none));
}

TEST_CASE("free configurations next to uncertified pieces: found where free space is a hair away, not elsewhere",
          "[planner][certified]")
{
    // Free only beyond a plane 2e-4 of the first bound's width past the first point; the second
    // point has no free space near it.
    const Eigen::VectorXd width = (Eigen::VectorXd(3) << 2.0, 6.0, 0.5).finished();
    const Eigen::VectorXd near = (Eigen::VectorXd(3) << 0.3, -1.0, 0.1).finished();
    const Eigen::VectorXd far = (Eigen::VectorXd(3) << -0.5, 2.0, 0.0).finished();
    const double plane = near(0) + 2e-4 * width(0);
    std::size_t checks = 0;
    auto isValid = [&](const double *q) {
        ++checks;
        return q[0] > plane;  // far(0) = -0.5 is nowhere near it
    };
    ompl::RNG rng(4);
    std::vector<std::vector<double>> without;
    const std::vector<std::vector<double>> found = detail::freeNear({near, far}, width, isValid, rng, 16, without);
    REQUIRE(found.size() == 1);
    REQUIRE(without.size() == 1);
    CHECK(without[0] == std::vector<double>(far.data(), far.data() + 3));
    CHECK(found[0][0] > plane);
    for (int i = 0; i < 3; ++i)
        CHECK(std::abs(found[0][i] - near(i)) <= 3e-3 * width(i) + 1e-15);
    CHECK(checks <= 2 * 4 * 16);
}

TEST_CASE("proof_level=certified: the enclosed goal is proven at level certified, verify and the file agree",
          "[planner][certified]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    auto setup = scene::makeSimpleSetup(kScenes + "/point2d_enclosed_goal.yaml");
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    REQUIRE(planner->params().setParam("proof_level", "certified"));
    setup->setPlanner(planner);
    REQUIRE(setup->solve(test_support::proofSeconds(120.0)) == ob::PlannerStatus::INFEASIBLE);
    const auto p = planner->getProof();
    REQUIRE(p);
    CHECK(p->level == "certified");

    const auto s = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/point2d_enclosed_goal.yaml"));
    const scene::SceneChecker checker(s);
    const proof::CertificationModel model = proof::certificationModel(*s);
    const proof::ProofVerdict v = proof::verifyProof(*p, validityOf(checker), model, {});
    CHECK(v.valid);
    CHECK(v.level == "certified");
    CHECK(v.facetsCertified == v.facets);

    const std::string file = test_support::temporaryFile("certified_tests_proof.bin");
    proof::saveProof(*p, file);
    const proof::InfeasibilityProof loaded = proof::loadProof(file);
    CHECK(loaded.level == "certified");
    CHECK(proof::verifyProof(loaded, validityOf(checker), model, {}).level == "certified");
    // Against the feasible twin the proof is refused at every level.
    const auto twin = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/point2d_open_goal.yaml"));
    const scene::SceneChecker twinChecker(twin);
    CHECK_FALSE(proof::verifyProof(loaded, validityOf(twinChecker), proof::certificationModel(*twin), {}).valid);
}

TEST_CASE("a proof refused for chords into the enclosed room is traced again at a shifted level, and certified",
          "[planner][certified]")
{
    // The enclosed goal's refused proofs have their free facet points where the surface cuts the
    // room's inner corners (M > 0 there): the same training traced at M = -s < 0 proves, with
    // the shifted function in the proof (planner/level_search.h). Seeds 1-3 each did so at the
    // first refusal on 2026-12-18. PRM grows its roadmap in time slices, so under load a seed's
    // run differs: in a fresh-clone CI run of 2026-12-21 all three runs proved without a shift.
    // One of twelve runs is asked for; the loop stops at the first. (OMPL warns at each later
    // seed that random generators made before it keep their streams; the planner's, made after,
    // take the new seed.)
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto s = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/point2d_enclosed_goal.yaml"));
    const scene::SceneChecker checker(s);
    const proof::CertificationModel model = proof::certificationModel(*s);
    int shiftedProofs = 0;
    for (int seed = 1; seed <= 12 && shiftedProofs == 0; ++seed)
    {
        const test_support::CertifiedRoomRun run =
            test_support::certifiedRun(kScenes + "/point2d_enclosed_goal.yaml", seed, {});
        const auto &p = run.proof;
        if (!p)
            continue;  // the time limit, under load
        const std::vector<std::string> &outcomes = run.outcomes;
        if (outcomes.back().rfind("level M = -", 0) != 0)
            continue;
        ++shiftedProofs;
        // The line before is a refusal of the same training: at M = 0, or at a level shifted too
        // little (certification refused) or too far (free vertices).
        REQUIRE(outcomes.size() >= 2);
        const std::string &before = outcomes[outcomes.size() - 2];
        INFO(before);
        CHECK((before.find("proof not certified") != std::string::npos ||
               before.find("free points returned") != std::string::npos));
        const proof::ProofVerdict v = proof::verifyProof(*p, validityOf(checker), model, {});
        CHECK(v.valid);
        CHECK(v.level == "certified");
        // The proof holds the shifted function: its start and goal values are that function's.
        const manifold::RbfFunction f = p->function();
        CHECK(f.value(p->toUnit(p->start)) == p->valueAtStart);
        CHECK(f.value(p->toUnit(p->goal)) == p->valueAtGoal);
    }
    CHECK(shiftedProofs == 1);
}

TEST_CASE("level_retraces is settable by name and refuses a negative count", "[planner][certified]")
{
    auto setup = scene::makeSimpleSetup(kScenes + "/point2d_enclosed_goal.yaml");
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    CHECK(planner->getLevelRetraces() == 3);
    CHECK(planner->params().setParam("level_retraces", "0"));
    CHECK(planner->getLevelRetraces() == 0);
    CHECK_THROWS_AS(planner->setLevelRetraces(-1), ompl::Exception);
}

TEST_CASE("proof_level is settable by name, and certified needs a scene's problem", "[planner][certified]")
{
    auto setup = scene::makeSimpleSetup(kScenes + "/point2d_enclosed_goal.yaml");
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    CHECK(planner->params().setParam("proof_level", "vertices"));
    CHECK_THROWS_WITH(planner->setProofLevel("facets"), Catch::Matchers::ContainsSubstring("'vertices' or 'certified'"));
    CHECK(planner->getProofLevel() == "vertices");

    // A plain OMPL checker has no sphere model to certify with: a clear error at setup.
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup plain(space);
    plain.setStateValidityChecker([](const ob::State *) { return true; });
    auto generic = std::make_shared<InfeasibilityPRM>(plain.getSpaceInformation());
    REQUIRE(generic->params().setParam("proof_level", "certified"));
    plain.setPlanner(generic);
    plain.getSpaceInformation()->setup();
    CHECK_THROWS_AS(generic->setup(), ompl::Exception);
}
