// Manifold tracing against GUDHI's Manifold_tracing, edge for edge, and its own properties.
#include <cmath>
#include <set>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "tracing_test_support.h"

using namespace tracing_test;
using Catch::Matchers::ContainsSubstring;
using coxeter::CoxeterTriangulation;

namespace
{
    Gudhi::coxeter_triangulation::Coxeter_triangulation<> gudhiCox(int n, double lambda, const Eigen::VectorXd &offset)
    {
        Gudhi::coxeter_triangulation::Coxeter_triangulation<> cox(static_cast<std::size_t>(n));
        cox.change_matrix(lambda * cox.matrix());
        cox.change_offset(offset);
        return cox;
    }

    Eigen::VectorXd randomOffset(int n, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-0.5, 0.5);
        Eigen::VectorXd o(n);
        for (int i = 0; i < n; ++i)
            o(i) = u(rng);
        return o;
    }

    // Traces with GUDHI and with us on GUDHI's exact triangulation; requires identical edges.
    template <int N>
    void requireEqualToGudhi(const manifold::ImplicitFunction &f, double lambda, unsigned offsetSeed,
                             const Eigen::MatrixXd &seeds)
    {
        const auto cox = gudhiCox(N, lambda, randomOffset(N, offsetSeed));
        const GudhiTrace expected = gudhiTrace<N>(f, cox, seeds);
        const CoxeterTriangulation ours(cox.matrix(), cox.offset());
        tracing::TracingOptions options;
        options.threads = 2;
        const tracing::TracedManifold got = tracing::traceManifold(f, ours, seeds, box(N, 100.0), options);
        INFO("N = " << N << ", lambda = " << lambda << ", GUDHI edges " << expected.edges.size());
        REQUIRE(expected.edges.size() > 50);
        REQUIRE(got.edges.size() == expected.edges.size());
        REQUIRE(got.edges == expected.edges);
        double worst = 0.0;
        for (std::size_t k = 0; k < got.points.size(); ++k)
            worst = std::max(worst, std::abs(got.points[k] - expected.points[k]));
        CHECK(worst <= 1e-9);
        CHECK_FALSE(got.leavesBounds);
        CHECK_FALSE(got.truncated);
        CHECK(got.statistics.seedsLocated == static_cast<std::size_t>(seeds.rows()));
    }
}  // namespace

TEMPLATE_TEST_CASE("tracing a sphere equals GUDHI edge for edge", "[tracing][gudhi]", (std::integral_constant<int, 2>),
                   (std::integral_constant<int, 3>), (std::integral_constant<int, 4>),
                   (std::integral_constant<int, 5>), (std::integral_constant<int, 6>))
{
    constexpr int N = TestType::value;
    const double lambdas[][2] = {{0, 0}, {0, 0}, {0.04, 0.11}, {0.09, 0.2}, {0.2, 0.33}, {0.4, 0.5}, {0.55, 0.75}};
    const manifold::SphereFunction sphere(Eigen::VectorXd::Constant(N, 0.05), 1.0);
    const Eigen::MatrixXd seeds = raySeeds(sphere, 3, 3.0, 10 + N);
    for (const double lambda : lambdas[N])
        for (unsigned offsetSeed : {1u, 2u})
            requireEqualToGudhi<N>(sphere, lambda, offsetSeed + 10 * N, seeds);
}

TEMPLATE_TEST_CASE("tracing a 200-centre RBF sum equals GUDHI edge for edge", "[tracing][gudhi]",
                   (std::integral_constant<int, 2>), (std::integral_constant<int, 3>),
                   (std::integral_constant<int, 4>), (std::integral_constant<int, 5>),
                   (std::integral_constant<int, 6>))
{
    constexpr int N = TestType::value;
    const double lambdas[][2] = {{0, 0}, {0, 0}, {0.03, 0.07}, {0.1, 0.15}, {0.3, 0.4}, {0.5, 0.6}, {0.75, 0.9}};
    const manifold::RbfFunction rbf = lumpyRbf(N, 200, 100 + N);
    REQUIRE(rbf.value(Eigen::VectorXd::Zero(N)) > 0.0);
    const Eigen::MatrixXd seeds = raySeeds(rbf, 4, 6.0, 20 + N);
    for (const double lambda : lambdas[N])
        requireEqualToGudhi<N>(rbf, lambda, 7u + N, seeds);
}

TEST_CASE("tracing is deterministic whatever the thread count", "[tracing]")
{
    const manifold::RbfFunction rbf = lumpyRbf(4, 200, 3);
    const Eigen::MatrixXd seeds = raySeeds(rbf, 5, 6.0, 4);
    const auto tri = CoxeterTriangulation::coxeter(4, 0.15, randomOffset(4, 5));
    tracing::TracingOptions one, three;
    one.threads = 1;
    three.threads = 3;
    const auto a = tracing::traceManifold(rbf, tri, seeds, box(4, 100.0), one);
    const auto b = tracing::traceManifold(rbf, tri, seeds, box(4, 100.0), three);
    REQUIRE(a.edges.size() > 1000);
    CHECK(a.edges == b.edges);
    CHECK(a.points == b.points);
    CHECK(a.statistics.functionEvaluations == b.statistics.functionEvaluations);
    // Sorted, unique keys; each vertex evaluated once (fewer evaluations than edge ends).
    CHECK(std::is_sorted(a.edges.begin(), a.edges.end()));
    CHECK(std::adjacent_find(a.edges.begin(), a.edges.end()) == a.edges.end());
    CHECK(a.statistics.functionEvaluations < 2 * a.statistics.edgesTested);
}

namespace
{
    // M(q) = q_0 + 0.3 q_1 - 0.1 q_2 - 0.2: a plane, unbounded, through the box.
    class PlaneFunction : public manifold::ImplicitFunction
    {
    public:
        int dimension() const override
        {
            return 3;
        }
        void values(const double *p, std::size_t count, double *v) const override
        {
            for (std::size_t k = 0; k < count; ++k)
                v[k] = p[3 * k] + 0.3 * p[3 * k + 1] - 0.1 * p[3 * k + 2] - 0.2;
        }
        void valuesAndGradients(const double *p, std::size_t count, double *v, double *g) const override
        {
            values(p, count, v);
            for (std::size_t k = 0; k < count; ++k)
            {
                g[3 * k] = 1.0;
                g[3 * k + 1] = 0.3;
                g[3 * k + 2] = -0.1;
            }
        }
    };
}  // namespace

TEST_CASE("a plane through the bounds gives a finite trace that reports leaving them", "[tracing]")
{
    const PlaneFunction plane;
    Eigen::MatrixXd seed(1, 3);
    seed << 0.2, 0.0, 0.0;
    const double lambda = 0.1;
    const auto tri = CoxeterTriangulation::coxeter(3, lambda, Eigen::VectorXd::Constant(3, 0.013));
    const auto traced = tracing::traceManifold(plane, tri, seed, box(3, 1.0));
    REQUIRE(traced.edges.size() > 100);
    CHECK(traced.leavesBounds);
    CHECK(traced.statistics.edgesBeyondBounds > 0);
    CHECK_FALSE(traced.truncated);
    // Nothing is traced much beyond the box: two simplices at most (one margin, one edge).
    const double reach = 1.0 + 2.0 * 2.0 * lambda;
    for (double x : traced.points)
        CHECK(std::abs(x) <= reach);
    // Every point lies on the plane (it is linear, so interpolation is exact up to rounding).
    for (std::size_t k = 0; k < traced.edges.size(); ++k)
    {
        double v = 0.0;
        plane.values(traced.points.data() + 3 * k, 1, &v);
        CHECK(std::abs(v) <= 1e-12);
    }
}

TEST_CASE("refined intersection points lie on the surface", "[tracing]")
{
    const manifold::RbfFunction rbf = lumpyRbf(3, 200, 8);
    const Eigen::MatrixXd seeds = raySeeds(rbf, 2, 6.0, 9);
    const auto tri = CoxeterTriangulation::coxeter(3, 0.1, randomOffset(3, 10));
    tracing::TracingOptions refined;
    refined.refinePoints = true;
    refined.refineTolerance = 1e-12;
    const auto plain = tracing::traceManifold(rbf, tri, seeds, box(3, 100.0));
    const auto exact = tracing::traceManifold(rbf, tri, seeds, box(3, 100.0), refined);
    REQUIRE(plain.edges == exact.edges);
    double worstPlain = 0.0, worstExact = 0.0;
    for (std::size_t k = 0; k < exact.edges.size(); ++k)
    {
        double a = 0.0, b = 0.0;
        rbf.values(plain.points.data() + 3 * k, 1, &a);
        rbf.values(exact.points.data() + 3 * k, 1, &b);
        worstPlain = std::max(worstPlain, std::abs(a));
        worstExact = std::max(worstExact, std::abs(b));
    }
    CHECK(worstExact <= 1e-12);
    CHECK(worstPlain > worstExact);
}

TEST_CASE("tracing rejects inputs of the wrong shape with a clear error", "[tracing]")
{
    const manifold::SphereFunction sphere(Eigen::VectorXd::Zero(3), 1.0);
    const auto tri3 = CoxeterTriangulation::coxeter(3, 0.2, Eigen::VectorXd::Zero(3));
    const auto tri4 = CoxeterTriangulation::coxeter(4, 0.2, Eigen::VectorXd::Zero(4));
    const Eigen::MatrixXd seeds3 = Eigen::MatrixXd::Zero(1, 3);
    CHECK_THROWS_WITH(tracing::traceManifold(sphere, tri4, Eigen::MatrixXd::Zero(1, 4), box(4, 1.0)),
                      ContainsSubstring("the function has dimension 3"));
    CHECK_THROWS_WITH(tracing::traceManifold(sphere, tri3, Eigen::MatrixXd::Zero(1, 2), box(3, 1.0)),
                      ContainsSubstring("seeds"));
    tracing::BoundsBox inverted = box(3, 1.0);
    inverted.lower(1) = 2.0;
    CHECK_THROWS_WITH(tracing::traceManifold(sphere, tri3, seeds3, inverted), ContainsSubstring("axis 1"));
    // A seed that is not a number is skipped, not fatal.
    Eigen::MatrixXd nanSeed = seeds3;
    nanSeed(0, 0) = std::nan("");
    const auto traced = tracing::traceManifold(sphere, tri3, nanSeed, box(3, 1.0));
    CHECK(traced.statistics.seedsLocated == 0);
    CHECK(traced.edges.empty());
}

TEMPLATE_TEST_CASE("tracing works up to N = 8 (beyond GUDHI's tested range)", "[tracing]",
                   (std::integral_constant<int, 7>), (std::integral_constant<int, 8>))
{
    constexpr int N = TestType::value;
    const manifold::SphereFunction sphere(Eigen::VectorXd::Constant(N, 0.01), 1.0);
    const Eigen::MatrixXd seeds = raySeeds(sphere, 2, 3.0, 70 + N);
    const auto tri = CoxeterTriangulation::coxeter(N, N == 7 ? 1.1 : 0.8, randomOffset(N, 71));
    const auto traced = tracing::traceManifold(sphere, tri, seeds, box(N, 100.0));
    REQUIRE(traced.edges.size() > 100);
    CHECK_FALSE(traced.leavesBounds);
    // Every point lies on its edge, between two vertices of opposite sign, near the sphere.
    const coxeter::LatticeMap<N> map = tri.latticeMap<N>();
    for (std::size_t k = 0; k < traced.edges.size(); ++k)
    {
        const coxeter::Edge<N> e = coxeter::unpackEdgeKey<N>(traced.edges[k]);
        double x0[N], x1[N], f0 = 0.0, f1 = 0.0;
        coxeter::cartesian<N>(map, e.base, x0);
        coxeter::cartesian<N>(map, coxeter::edgeEnd<N>(e), x1);
        sphere.values(x0, 1, &f0);
        sphere.values(x1, 1, &f1);
        REQUIRE(((f0 <= 0.0 && f1 >= 0.0) || (f0 >= 0.0 && f1 <= 0.0)));
        // The point is on the segment, so within one edge length of the sphere it crosses.
        double r2 = 0.0, length2 = 0.0;
        for (int i = 0; i < N; ++i)
        {
            r2 += (traced.points[k * N + i] - 0.01) * (traced.points[k * N + i] - 0.01);
            length2 += (x1[i] - x0[i]) * (x1[i] - x0[i]);
        }
        REQUIRE(std::abs(std::sqrt(r2) - 1.0) <= std::sqrt(length2) + 1e-12);
    }
}
