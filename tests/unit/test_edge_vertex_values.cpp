// proof::EdgeVertexValues, the device examination's cache of M at one edge's coface vertices:
// every vertex of every full coface of an edge has a slot, two vertices share one only when they
// are the same vertex, an edge's cofaces meet 2^p + 2^(N + 1 - p) - 2 vertices, and M is
// evaluated once at each of them with the values an uncached evaluation gives.
#include <map>
#include <random>
#include <set>
#include <vector>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/coxeter/queries.h"
#include "ompl_infeas/proof/edge_vertex_values.h"

using ompl_infeas::coxeter::Edge;
using ompl_infeas::coxeter::PartMask;
using ompl_infeas::coxeter::Simplex;
using ompl_infeas::coxeter::Vertex;
using ompl_infeas::proof::EdgeVertexValues;

TEMPLATE_TEST_CASE("an edge's coface vertices each get one slot of the edge's cache, and M once each",
                   "[proof][ownership]", (std::integral_constant<int, 2>), (std::integral_constant<int, 3>),
                   (std::integral_constant<int, 5>), (std::integral_constant<int, 6>),
                   (std::integral_constant<int, 8>))
{
    constexpr int N = TestType::value;
    std::mt19937 random(20261223u + N);
    std::uniform_int_distribution<int> coordinate(-1000, 1000);
    std::uniform_int_distribution<int> masks(1, (1 << N) - 1);
    for (int trial = 0; trial < 40; ++trial)
    {
        Edge<N> edge{};
        for (int i = 0; i < N; ++i)
            edge.base.c[i] = coordinate(random);
        edge.mask = static_cast<PartMask>(masks(random));
        EdgeVertexValues<N> cache(edge.base);
        std::map<std::vector<int>, int> slotOf;
        std::set<int> slots;
        int evaluations = 0;
        const auto value = [](const Vertex<N> &u) {
            double v = 0.5;
            for (int i = 0; i < N; ++i)
                v = v * 1.7 + u.c[i];
            return v;
        };
        ompl_infeas::coxeter::forEachFullCoface<N>(edge, [&](const Simplex<N> &s) {
            Vertex<N> u[N + 1];
            ompl_infeas::coxeter::fullSimplexVertices<N>(s, u);
            for (int j = 0; j <= N; ++j)
            {
                const int slot = cache.slot(u[j]);
                REQUIRE(slot >= 0);
                REQUIRE(slot < EdgeVertexValues<N>::kSlots);
                const std::vector<int> key(u[j].c, u[j].c + N);
                const auto [at, added] = slotOf.emplace(key, slot);
                CHECK(at->second == slot);
                if (added)
                    CHECK(slots.insert(slot).second);  // a new vertex, a new slot
                const double x[1] = {0.0};
                const double got = cache(u[j], x, [&](const double *) {
                    ++evaluations;
                    return value(u[j]);
                });
                CHECK(got == value(u[j]));
            }
        });
        const int p = __builtin_popcount(edge.mask);
        CHECK(slotOf.size() == static_cast<std::size_t>((1 << p) + (1 << (N + 1 - p)) - 2));
        CHECK(evaluations == static_cast<int>(slotOf.size()));
    }
}

TEST_CASE("a vertex that is no coface vertex of the edge is evaluated, not cached", "[proof][ownership]")
{
    const Vertex<3> base{{4, -2, 7}};
    EdgeVertexValues<3> cache(base);
    CHECK(cache.slot(Vertex<3>{{5, -3, 7}}) == -1);  // up and down at once
    CHECK(cache.slot(Vertex<3>{{6, -2, 7}}) == -1);  // two steps
    CHECK(cache.slot(Vertex<3>{{3, -3, 6}}) == (1 << 3) + 7);
    int evaluations = 0;
    const double x[1] = {0.0};
    for (int k = 0; k < 3; ++k)
        CHECK(cache(Vertex<3>{{6, -2, 7}}, x, [&](const double *) { return double(++evaluations); }) == k + 1);
}
