// Permutahedral queries against GUDHI's Permutahedral_representation, N = 2..6.
#include <set>
#include <type_traits>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include "coxeter_test_support.h"
#include "ompl_infeas/coxeter/locate_exact.h"
#include "ompl_infeas/coxeter/queries.h"

using namespace coxeter_test;

#define OMPL_INFEAS_GUDHI_DIMENSIONS                                                                          \
    (std::integral_constant<int, 2>), (std::integral_constant<int, 3>), (std::integral_constant<int, 4>), \
        (std::integral_constant<int, 5>), (std::integral_constant<int, 6>)

namespace
{
    template <int N>
    std::set<Flat> gudhiFaces(const Simplex<N> &s, std::size_t dim)
    {
        std::set<Flat> out;
        const GudhiSimplex g = toGudhi<N>(s);  // GUDHI's ranges point into the simplex: keep it alive
        for (const auto &f : g.face_range(dim))
            out.insert(flat<N>(fromGudhi<N>(f)));
        return out;
    }

    template <int N>
    std::set<Flat> gudhiCofaces(const Simplex<N> &s, std::size_t dim)
    {
        std::set<Flat> out;
        const GudhiSimplex g = toGudhi<N>(s);
        for (const auto &f : g.coface_range(dim))
            out.insert(flat<N>(fromGudhi<N>(f)));
        return out;
    }

    template <int N>
    std::set<Flat> ourEdges(const Simplex<N> &s)
    {
        std::set<Flat> out;
        forEachEdge<N>(s, [&](const Edge<N> &e) { out.insert(flat<N>(e)); });
        return out;
    }
}  // namespace

TEMPLATE_TEST_CASE("canonical simplices are GUDHI's, vertex for vertex", "[coxeter][gudhi]", OMPL_INFEAS_GUDHI_DIMENSIONS)
{
    constexpr int N = TestType::value;
    std::mt19937 rng(1000 + N);
    for (int trial = 0; trial < 200; ++trial)
    {
        const Simplex<N> s = randomSimplex<N>(rng, trial % (N + 1));
        std::set<std::vector<int>> ours, theirs;
        for (int j = 0; j <= s.dim; ++j)
        {
            const Vertex<N> v = vertexOf<N>(s, j);
            ours.insert(std::vector<int>(v.c, v.c + N));
        }
        const GudhiSimplex g = toGudhi<N>(s);
        for (const auto &v : g.vertex_range())
            theirs.insert(v);
        REQUIRE(ours == theirs);
        REQUIRE(static_cast<int>(ours.size()) == s.dim + 1);
        // The base is the smallest vertex, and GUDHI agrees it is the canonical form.
        CHECK(std::vector<int>(s.base.c, s.base.c + N) == *ours.begin());
        CHECK(fromGudhi<N>(toGudhi<N>(s)) == s);
    }
}

TEMPLATE_TEST_CASE("edges of N-simplices and of 2-simplices equal GUDHI's faces", "[coxeter][gudhi]",
                   OMPL_INFEAS_GUDHI_DIMENSIONS)
{
    constexpr int N = TestType::value;
    std::mt19937 rng(2000 + N);
    for (int trial = 0; trial < 100; ++trial)
    {
        const Simplex<N> full = randomSimplex<N>(rng, N);
        const std::set<Flat> edges = ourEdges<N>(full);
        REQUIRE(edges.size() == static_cast<std::size_t>(N * (N + 1) / 2));
        REQUIRE(edges == gudhiFaces<N>(full, 1));

        const Simplex<N> triangle = randomSimplex<N>(rng, 2);
        const std::set<Flat> sides = ourEdges<N>(triangle);
        REQUIRE(sides.size() == 3);
        REQUIRE(sides == gudhiFaces<N>(triangle, 1));
    }
}

TEMPLATE_TEST_CASE("2-simplex cofaces of edges equal GUDHI's, with the closed-form count", "[coxeter][gudhi]",
                   OMPL_INFEAS_GUDHI_DIMENSIONS)
{
    constexpr int N = TestType::value;
    std::mt19937 rng(3000 + N);
    for (int trial = 0; trial < 200; ++trial)
    {
        const Edge<N> e = randomEdge<N>(rng);
        std::set<Flat> ours;
        int visits = 0;
        forEachTriangleCoface<N>(e, [&](const Simplex<N> &t) {
            ++visits;
            ours.insert(flat<N>(t));
            // Each coface is canonical and has the edge among its sides.
            Simplex<N> c = t;
            canonicalize<N>(c);
            CHECK(c == t);
            CHECK(ourEdges<N>(t).count(flat<N>(e)) == 1);
        });
        REQUIRE(visits == triangleCofaceCount<N>(e));
        REQUIRE(ours.size() == static_cast<std::size_t>(visits));
        REQUIRE(ours == gudhiCofaces<N>(toSimplex<N>(e), 2));
    }
}

TEMPLATE_TEST_CASE("N-simplex cofaces of edges equal GUDHI's, with the count |p1|!|p2|!", "[coxeter][gudhi]",
                   OMPL_INFEAS_GUDHI_DIMENSIONS)
{
    constexpr int N = TestType::value;
    std::mt19937 rng(4000 + N);
    for (int trial = 0; trial < 40; ++trial)
    {
        const Edge<N> e = randomEdge<N>(rng);
        std::set<Flat> ours;
        int visits = 0;
        forEachFullCoface<N>(e, [&](const Simplex<N> &s) {
            ++visits;
            ours.insert(flat<N>(s));
            CHECK(s.dim == N);
        });
        REQUIRE(visits == fullCofaceCount<N>(e));
        REQUIRE(ours.size() == static_cast<std::size_t>(visits));
        REQUIRE(ours == gudhiCofaces<N>(toSimplex<N>(e), N));
    }
}

TEMPLATE_TEST_CASE("N-simplex cofaces of any simplex equal GUDHI's", "[coxeter][gudhi]", OMPL_INFEAS_GUDHI_DIMENSIONS)
{
    constexpr int N = TestType::value;
    std::mt19937 rng(4500 + N);
    for (int trial = 0; trial < 60; ++trial)
    {
        const Simplex<N> face = randomSimplex<N>(rng, 2 + trial % (N - 1));
        std::set<Flat> ours;
        int visits = 0;
        forEachFullCoface<N>(face, [&](const Simplex<N> &s) {
            ++visits;
            ours.insert(flat<N>(s));
        });
        REQUIRE(ours.size() == static_cast<std::size_t>(visits));
        REQUIRE(ours == gudhiCofaces<N>(face, N));
    }
}

TEST_CASE("exact location puts rational points on the right face", "[coxeter]")
{
    Simplex<3> s{};
    const std::int64_t onEdge[3] = {7, 1, 6};  // (7, 1, 6) / 6 = (1 + 1/6, 1/6, 1): an edge
    locateExact<3>(onEdge, 6, s);
    CHECK(s.dim == 1);
    CHECK(s.base == Vertex<3>{{1, 0, 1}});
    CHECK(s.parts[0] == 0b0011);
    const std::int64_t negative[3] = {-1, -5, -3};  // (-1/6, -5/6, -1/2)
    locateExact<3>(negative, 6, s);
    CHECK(s.dim == 3);
    CHECK(s.base == Vertex<3>{{-1, -1, -1}});
    CHECK(s.parts[0] == 0b0001);  // fractional parts 5/6, 1/6, 1/2
    CHECK(s.parts[1] == 0b0100);
    CHECK(s.parts[2] == 0b0010);
}

TEST_CASE("canonicalize rotates the part holding N to the end without changing the simplex", "[coxeter]")
{
    constexpr int N = 3;
    // Base (0,0,0), partition ({3}, {0}, {1, 2}): vertices (0,0,0), (-1,-1,-1), (0,-1,-1).
    Simplex<N> s{};
    s.dim = 2;
    s.parts[0] = 0b1000;
    s.parts[1] = 0b0001;
    s.parts[2] = 0b0110;
    canonicalize<N>(s);
    CHECK(s.parts[2] == 0b1000);
    CHECK(s.base == Vertex<N>{{-1, -1, -1}});
    CHECK(vertexOf<N>(s, 1) == Vertex<N>{{0, -1, -1}});
    CHECK(vertexOf<N>(s, 2) == Vertex<N>{{0, 0, 0}});
}
