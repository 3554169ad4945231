// Batch triangulation: coarse trace, N-simplex cofaces, local subdivision into the fine lattice.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "ompl_infeas/coxeter/lattice_map.h"
#include "ompl_infeas/coxeter/queries.h"
#include "ompl_infeas/tracing/batch_triangulation.h"
#include "ompl_infeas/tracing/crossing.h"
#include "ompl_infeas/tracing/subdivision_template.h"
#include "tracing_test_support.h"

using namespace tracing_test;
using coxeter::CoxeterTriangulation;
using Catch::Matchers::ContainsSubstring;

namespace
{
    long binomial(int n, int k)
    {
        long r = 1;
        for (int i = 1; i <= k; ++i)
            r = r * (n - k + i) / i;
        return r;
    }
}  // namespace

TEMPLATE_TEST_CASE("the subdivision template holds the fine lattice points and edges of one simplex", "[batch]",
                   (std::integral_constant<int, 2>), (std::integral_constant<int, 3>),
                   (std::integral_constant<int, 4>), (std::integral_constant<int, 6>))
{
    constexpr int N = TestType::value;
    // k = 1: the simplex itself, N + 1 vertices and N (N + 1) / 2 edges.
    const auto one = tracing::makeSubdivisionTemplate<N>(1);
    CHECK(one.points.size() == static_cast<std::size_t>(N + 1));
    CHECK(one.edges.size() == static_cast<std::size_t>(N * (N + 1) / 2));
    for (int k : {2, 3, 5})
    {
        const auto t = tracing::makeSubdivisionTemplate<N>(k);
        CHECK(static_cast<long>(t.points.size()) == binomial(k + N, N));
        for (const auto &e : t.edges)
        {
            coxeter::Vertex<N> end = t.points[e.from];
            coxeter::addPart<N>(end, e.mask);
            REQUIRE(end == t.points[e.to]);
            REQUIRE(tracing::insideCanonicalSimplex<N>(t.points[e.from], k));
            REQUIRE(tracing::insideCanonicalSimplex<N>(t.points[e.to], k));
        }
        if (N == 2)
            CHECK(t.edges.size() == static_cast<std::size_t>(3 * k * (k + 1) / 2));  // a triangle cut k times
    }
    CHECK_THROWS_WITH(tracing::makeSubdivisionTemplate<N>(0), ContainsSubstring("k is 0"));
}

TEST_CASE("every fine edge batch triangulation reports is a crossing edge of the fine triangulation", "[batch]")
{
    constexpr int N = 4;
    const manifold::RbfFunction rbf = lumpyRbf(N, 200, 41);
    const Eigen::MatrixXd seeds = raySeeds(rbf, 4, 6.0, 42);
    const auto fine = CoxeterTriangulation::coxeter(N, 0.08, Eigen::VectorXd::Constant(N, 0.031));
    tracing::BatchOptions batch;
    batch.k = 3;
    const auto result = tracing::batchTriangulate(rbf, fine, seeds, box(N, 100.0), {}, batch);
    REQUIRE(result.coarse.edges.size() > 100);
    REQUIRE(result.fine.edges.size() > result.coarse.edges.size());
    CHECK(result.statistics.coarseSimplices > 0);
    const coxeter::LatticeMap<N> map = fine.latticeMap<N>();
    for (std::size_t k = 0; k < result.fine.edges.size(); ++k)
    {
        const coxeter::Edge<N> e = coxeter::unpackEdgeKey<N>(result.fine.edges[k]);
        REQUIRE(e.mask != 0);
        REQUIRE(e.mask < (1u << N));
        double x0[N], x1[N], f0 = 0.0, f1 = 0.0;
        coxeter::cartesian<N>(map, e.base, x0);
        coxeter::cartesian<N>(map, coxeter::edgeEnd<N>(e), x1);
        rbf.values(x0, 1, &f0);
        rbf.values(x1, 1, &f1);
        REQUIRE(tracing::crosses(f0, f1));
        double expected[N];
        tracing::crossingPoint<N>(x0, x1, f0, f1, expected);
        for (int i = 0; i < N; ++i)
            REQUIRE(result.fine.points[k * N + i] == expected[i]);
    }
    CHECK(std::is_sorted(result.fine.edges.begin(), result.fine.edges.end()));
    CHECK(std::adjacent_find(result.fine.edges.begin(), result.fine.edges.end()) == result.fine.edges.end());
}

TEMPLATE_TEST_CASE("on a sphere much larger than the coarse simplices, batch triangulation equals direct tracing",
                   "[batch]", (std::integral_constant<int, 2>), (std::integral_constant<int, 3>),
                   (std::integral_constant<int, 4>), (std::integral_constant<int, 5>))
{
    constexpr int N = TestType::value;
    const double lambdas[] = {0, 0, 0.01, 0.05, 0.15, 0.25};
    const double lambda = lambdas[N];
    const manifold::SphereFunction sphere(Eigen::VectorXd::Constant(N, 0.02), 1.0);
    const Eigen::MatrixXd seeds = raySeeds(sphere, 2, 3.0, 50 + N);
    const auto fine = CoxeterTriangulation::coxeter(N, lambda, Eigen::VectorXd::Constant(N, 0.017));
    tracing::BatchOptions batch;
    batch.k = 2;
    const auto direct = tracing::traceManifold(sphere, fine, seeds, box(N, 100.0));
    const auto closed = tracing::batchTriangulate(sphere, fine, seeds, box(N, 100.0), {}, batch);
    batch.closeSurface = false;
    const auto open = tracing::batchTriangulate(sphere, fine, seeds, box(N, 100.0), {}, batch);
    INFO("N = " << N << ": direct " << direct.edges.size() << " edges, closed " << closed.fine.edges.size()
                << ", without closure " << open.fine.edges.size() << ", closure added "
                << closed.statistics.closureSimplices << " coarse simplices");
    REQUIRE(direct.edges.size() > 100);
    CHECK(closed.fine.edges == direct.edges);
    CHECK(closed.fine.points == direct.points);
    // Without closure it finds a subset: whatever lies in coarse simplices with a coarse crossing.
    CHECK(std::includes(direct.edges.begin(), direct.edges.end(), open.fine.edges.begin(), open.fine.edges.end()));
}

TEST_CASE("closure subdivides coarse simplices the surface crosses without a coarse sign change", "[batch]")
{
    // At this size a few fine crossings of the sphere sit in coarse simplices whose coarse
    // vertices are all outside it (the sphere bulges through a face): only closure finds them.
    const manifold::SphereFunction sphere(Eigen::VectorXd::Constant(3, 0.02), 1.0);
    const Eigen::MatrixXd seeds = raySeeds(sphere, 2, 3.0, 53);
    const auto fine = CoxeterTriangulation::coxeter(3, 0.03, Eigen::VectorXd::Constant(3, 0.017));
    tracing::BatchOptions batch;
    batch.k = 2;
    const auto direct = tracing::traceManifold(sphere, fine, seeds, box(3, 100.0));
    const auto closed = tracing::batchTriangulate(sphere, fine, seeds, box(3, 100.0), {}, batch);
    batch.closeSurface = false;
    const auto open = tracing::batchTriangulate(sphere, fine, seeds, box(3, 100.0), {}, batch);
    REQUIRE(open.fine.edges.size() < direct.edges.size());
    CHECK(std::includes(direct.edges.begin(), direct.edges.end(), open.fine.edges.begin(), open.fine.edges.end()));
    CHECK(closed.statistics.closureRounds >= 1);
    CHECK(closed.statistics.closureSimplices >= 1);
    CHECK(closed.fine.edges == direct.edges);
    CHECK(closed.fine.points == direct.points);
}

TEMPLATE_TEST_CASE("a pocket smaller than a coarse simplex is found from the seed's own coarse simplex",
                   "[batch]", (std::integral_constant<int, 3>), (std::integral_constant<int, 5>))
{
    // A bubble around one sample (what the SVM learns for a goal pocket): no coarse edge crosses
    // it, so only the seed's coarse simplex and closure can find it. The coarse lattice map
    // must locate the seed at the coarse scale (a bug once located it at the fine scale).
    constexpr int N = TestType::value;
    Eigen::VectorXd centre(N);
    for (int i = 0; i < N; ++i)
        centre(i) = 0.3 + 0.07 * i;
    const double radius = N == 3 ? 0.008 : 0.0157;
    const manifold::SphereFunction bubble(centre, radius);
    Eigen::MatrixXd seeds = centre.transpose();
    seeds(0, 0) += radius;
    const auto fine = CoxeterTriangulation::coxeter(N, 0.0064, Eigen::VectorXd::Constant(N, 0.0001));
    tracing::BatchOptions batch;
    batch.k = 4;
    const auto direct = tracing::traceManifold(bubble, fine, seeds, box(N, 1.0));
    const auto got = tracing::batchTriangulate(bubble, fine, seeds, box(N, 1.0), {}, batch);
    INFO("N = " << N << ": direct " << direct.edges.size() << ", batch " << got.fine.edges.size() << ", coarse edges "
                << got.statistics.coarseEdges);
    REQUIRE(direct.edges.size() > 50);
    CHECK(got.statistics.coarseEdges == 0);
    CHECK(got.fine.edges == direct.edges);
    CHECK(got.fine.points == direct.points);
}

TEST_CASE("batch triangulation does not depend on the batch size or the thread count", "[batch]")
{
    constexpr int N = 3;
    const manifold::RbfFunction rbf = lumpyRbf(N, 200, 61);
    const Eigen::MatrixXd seeds = raySeeds(rbf, 3, 6.0, 62);
    const auto fine = CoxeterTriangulation::coxeter(N, 0.05, Eigen::VectorXd::Constant(N, -0.02));
    tracing::BatchOptions all;
    all.k = 3;
    all.batchSize = 1u << 30;
    const auto reference = tracing::batchTriangulate(rbf, fine, seeds, box(N, 100.0), {}, all);
    REQUIRE(reference.statistics.batches == 1 + reference.statistics.closureRounds);
    REQUIRE(reference.fine.edges.size() > 1000);
    for (std::size_t size : {std::size_t{1}, std::size_t{7}})
        for (unsigned threads : {1u, 3u})
        {
            tracing::BatchOptions options = all;
            options.batchSize = size;
            options.threads = threads;
            const auto got = tracing::batchTriangulate(rbf, fine, seeds, box(N, 100.0), {}, options);
            CHECK(got.statistics.batches >= reference.statistics.coarseSimplices / size);
            CHECK(got.statistics.coarseSimplices == reference.statistics.coarseSimplices);
            CHECK(got.fine.edges == reference.fine.edges);
            CHECK(got.fine.points == reference.fine.points);
        }
}

TEST_CASE("an external evaluator of the vertex values gives the same surface, and its errors reach the caller",
          "[batch]")
{
    constexpr int N = 3;
    const manifold::RbfFunction rbf = lumpyRbf(N, 200, 61);
    const Eigen::MatrixXd seeds = raySeeds(rbf, 3, 6.0, 62);
    const auto fine = CoxeterTriangulation::coxeter(N, 0.05, Eigen::VectorXd::Constant(N, -0.02));
    tracing::BatchOptions options;
    options.k = 3;
    options.batchSize = 50;
    const auto reference = tracing::batchTriangulate(rbf, fine, seeds, box(N, 100.0), {}, options);
    REQUIRE(reference.fine.edges.size() > 1000);
    // The hook the CUDA backend uses, here with the CPU's own values: one call per batch.
    std::size_t calls = 0, evaluated = 0;
    options.evaluateValues = [&](const double *points, std::size_t count, double *values) {
        ++calls;
        evaluated += count;
        rbf.values(points, count, values);
    };
    const auto got = tracing::batchTriangulate(rbf, fine, seeds, box(N, 100.0), {}, options);
    CHECK(calls >= got.statistics.batches - got.statistics.closureRounds);
    CHECK(evaluated > 0);
    CHECK(got.fine.edges == reference.fine.edges);
    CHECK(got.fine.points == reference.fine.points);
    options.evaluateValues = [](const double *, std::size_t, double *) { throw std::runtime_error("device lost"); };
    CHECK_THROWS_WITH(tracing::batchTriangulate(rbf, fine, seeds, box(N, 100.0), {}, options),
                      ContainsSubstring("device lost"));
}
