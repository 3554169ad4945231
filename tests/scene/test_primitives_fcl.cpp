// Sphere vs box, cylinder and sphere, against FCL, on random pairs in every region.
#include <cmath>
#include <random>

#include <catch2/catch_test_macros.hpp>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "fcl_conversions.h"
#include "ompl_infeas/scene/primitives.h"

using namespace ompl_infeas::scene;
using fcl_conversions::fclPose;
using fcl_conversions::fclShape;

namespace
{
    struct Pair
    {
        Obstacle<double> obstacle;
        double centre[3];
        double radius;
    };

    RigidTransform<double> randomPose(std::mt19937 &rng)
    {
        std::normal_distribution<double> n(0.0, 1.0);
        double q[4] = {n(rng), n(rng), n(rng), n(rng)};
        const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (double &v : q)
            v /= norm;
        const double x = q[0], y = q[1], z = q[2], w = q[3];
        return RigidTransform<double>{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
                                       2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
                                       2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)},
                                      {n(rng), n(rng), n(rng)}};
    }

    // A sphere near the obstacle: its centre, in the obstacle frame, drawn per axis from inside,
    // beside or beyond the extent, so face, edge, vertex (side, cap, ring) regions all occur;
    // every fourth separated pair gets the radius that makes it touch exactly.
    Pair randomPair(std::mt19937 &rng, int type, bool touch)
    {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        Pair p{};
        p.obstacle.type = type;
        p.obstacle.pose = randomPose(rng);
        for (double &s : p.obstacle.size)
            s = 0.05 + u(rng);
        p.obstacle.bound = boundingRadius(type, p.obstacle.size);
        p.radius = 0.02 + 0.5 * u(rng);
        double local[3];
        for (int i = 0; i < 3; ++i)
        {
            const double extent = type == kBox        ? p.obstacle.size[i]
                                  : type == kCylinder ? (i == 2 ? p.obstacle.size[1] : p.obstacle.size[0])
                                                      : p.obstacle.size[0];
            const double sign = u(rng) < 0.5 ? -1.0 : 1.0;
            local[i] = sign * extent * (u(rng) < 0.4 ? u(rng) : 1.0 + 1.5 * u(rng) * p.radius / extent);
        }
        transformPoint(p.obstacle.pose, local, p.centre);
        const double distance = pointSignedDistance(p.obstacle, p.centre);
        if (touch && distance > 0.0)
            p.radius = distance;
        return p;
    }

    void compareWithFcl(int type, const char *name)
    {
        std::mt19937 rng(900 + type);
        int disagreements = 0, collisions = 0, separated = 0, distanceErrors = 0, touching = 0;
        constexpr int pairs = 100000;
        for (int k = 0; k < pairs; ++k)
        {
            Pair p = randomPair(rng, type, k % 4 == 0);
            const double margin = sphereMargin(p.obstacle, p.centre, p.radius);
            const bool ours = sphereCollides(p.obstacle, p.centre, p.radius);
            // Our exact test and our margin agree everywhere (they share no code path).
            if (ours != (margin <= 0.0) && std::abs(margin) > 1e-12)
                ++disagreements;
            fcl::CollisionObjectd obstacle(fclShape(p.obstacle), fclPose(p.obstacle.pose));
            fcl::CollisionObjectd sphere(std::make_shared<fcl::Sphered>(p.radius),
                                         fcl::Transform3d(Eigen::Translation3d(p.centre[0], p.centre[1], p.centre[2])));
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            fcl::collide(&obstacle, &sphere, request, result);
            const bool theirs = result.isCollision();
            if (std::abs(margin) > 1e-6 && ours != theirs)
                ++disagreements;
            if (margin > 1e-6)
            {
                ++separated;
                fcl::DistanceRequestd dr;
                fcl::DistanceResultd dres;
                fcl::distance(&obstacle, &sphere, dr, dres);
                if (std::abs(dres.min_distance - margin) > 1e-6 * std::max(1.0, margin))
                    ++distanceErrors;
            }
            collisions += ours ? 1 : 0;
            touching += std::abs(margin) <= 1e-12 ? 1 : 0;
        }
        INFO(name << ": " << collisions << " colliding, " << separated << " separated pairs");
        CHECK(collisions > pairs / 10);
        CHECK(touching > pairs / 10);
        CHECK(separated > pairs / 10);
        CHECK(disagreements == 0);
        CHECK(distanceErrors == 0);
    }
}  // namespace

TEST_CASE("sphere vs box agrees with FCL on 1e5 random pairs", "[scene][fcl]")
{
    compareWithFcl(kBox, "box");
}

TEST_CASE("sphere vs cylinder agrees with FCL on 1e5 random pairs", "[scene][fcl]")
{
    compareWithFcl(kCylinder, "cylinder");
}

TEST_CASE("sphere vs sphere agrees with FCL on 1e5 random pairs", "[scene][fcl]")
{
    compareWithFcl(kSphere, "sphere");
}

TEST_CASE("touching counts as collision, and margins are exact in each box region", "[scene]")
{
    Obstacle<double> box{kBox, identityTransform<double>(), {1.0, 2.0, 3.0}, std::sqrt(14.0)};
    const double face[3] = {1.5, 0.0, 0.0}, edge[3] = {1.3, 2.4, 0.0}, vertex[3] = {2.0, 3.0, 4.0};
    CHECK(sphereCollides(box, face, 0.5));          // exactly touching the face
    CHECK_FALSE(sphereCollides(box, face, 0.4999));
    CHECK(std::abs(sphereMargin(box, edge, 0.5) - 0.0) < 1e-15);  // 0.3-0.4-0.5 triangle to the edge
    CHECK(sphereCollides(box, edge, 0.5));
    CHECK_FALSE(sphereCollides(box, edge, 0.49));
    CHECK(std::abs(sphereMargin(box, vertex, 1.0) - (std::sqrt(3.0) - 1.0)) < 1e-15);
    const double inside[3] = {0.8, 0.0, 0.0};
    CHECK(std::abs(sphereMargin(box, inside, 0.1) - (-0.2 - 0.1)) < 1e-15);  // depth 0.2 below the face
    Obstacle<double> cylinder{kCylinder, identityTransform<double>(), {1.0, 1.0, 0.0}, std::sqrt(2.0)};
    const double ring[3] = {1.3, 0.0, 1.4};  // 0.3 beyond the side, 0.4 above the cap
    CHECK(std::abs(sphereMargin(cylinder, ring, 0.5)) < 1e-15);
    CHECK(sphereCollides(cylinder, ring, 0.5));
    CHECK_FALSE(sphereCollides(cylinder, ring, 0.49));
}

TEST_CASE("a sphere beyond the bounding ball by a gap is farther than the gap from the shape", "[scene]")
{
    // Facet certification skips such pairs (proof/piece_certifier.h): a pair it skips must be
    // one whose exact margin exceeds the gap, for each shape, at every gap.
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (const int type : {kBox, kCylinder, kSphere})
    {
        int beyond = 0, within = 0, wrong = 0, sphereMismatch = 0;
        for (int k = 0; k < 100000; ++k)
        {
            Pair p = randomPair(rng, type, false);
            // Spread the spheres out to the ball's edge and past it.
            const double push = 3.0 * u(rng);
            for (int i = 0; i < 3; ++i)
                p.centre[i] = p.obstacle.pose.t[i] + (1.0 + push) * (p.centre[i] - p.obstacle.pose.t[i]);
            const double gap = u(rng) < 0.25 ? 0.0 : u(rng);
            const double margin = sphereMargin(p.obstacle, p.centre, p.radius);
            const bool skipped = sphereBeyond(p.obstacle, p.centre, p.radius, gap);
            if (skipped)
            {
                ++beyond;
                wrong += margin > gap ? 0 : 1;
            }
            else
                ++within;
            // A sphere obstacle is its own bounding ball: there the test is exact.
            if (type == kSphere && std::abs(margin - gap) > 1e-12 && skipped != (margin > gap))
                ++sphereMismatch;
        }
        INFO("type " << type << ": " << beyond << " beyond, " << within << " within");
        CHECK(beyond > 10000);
        CHECK(within > 10000);
        CHECK(wrong == 0);
        CHECK(sphereMismatch == 0);
    }
}
