#include <random>
#include <set>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "coxeter_test_support.h"
#include "ompl_infeas/coxeter/edge_key_check.h"

using namespace coxeter_test;
using Catch::Matchers::ContainsSubstring;

TEMPLATE_TEST_CASE("edge keys round-trip up to the documented coordinate bound", "[coxeter][key]",
                   (std::integral_constant<int, 2>), (std::integral_constant<int, 3>),
                   (std::integral_constant<int, 4>), (std::integral_constant<int, 5>),
                   (std::integral_constant<int, 6>), (std::integral_constant<int, 7>),
                   (std::integral_constant<int, 8>))
{
    constexpr int N = TestType::value;
    static_assert(N + N * edgeKeyCoordinateBits<N>() <= 128, "key fits in 128 bits");
    std::mt19937 rng(6000 + N);
    std::uniform_int_distribution<std::int64_t> coord(edgeKeyMinCoordinate<N>(), edgeKeyMaxCoordinate<N>());
    std::uniform_int_distribution<int> maskBits(1, (1 << N) - 1);
    std::set<std::pair<std::uint64_t, std::uint64_t>> keys;
    for (int trial = 0; trial < 2000; ++trial)
    {
        Edge<N> e{};
        e.mask = static_cast<PartMask>(maskBits(rng));
        for (int i = 0; i < N; ++i)
        {
            const int pick = trial % 4;  // the extremes and random values
            e.base.c[i] = static_cast<std::int32_t>(pick == 0   ? edgeKeyMinCoordinate<N>()
                                                    : pick == 1 ? edgeKeyMaxCoordinate<N>()
                                                                : coord(rng));
        }
        e.base.c[trial % N] = static_cast<std::int32_t>(coord(rng));
        EdgeKey k{};
        REQUIRE(packEdgeKey<N>(e, k));
        REQUIRE(unpackEdgeKey<N>(k) == e);
        keys.insert({k.hi, k.lo});
    }
    // Packing is injective: as many distinct keys as distinct edges drawn (extremes repeat).
    CHECK(keys.size() > 1000);

    Edge<N> over{};
    over.mask = 1;
    over.base.c[N - 1] = static_cast<std::int32_t>(edgeKeyMaxCoordinate<N>() < 2147483647 ? edgeKeyMaxCoordinate<N>() + 1
                                                                                          : 0);
    if (edgeKeyMaxCoordinate<N>() < 2147483647)
    {
        EdgeKey k{};
        CHECK_FALSE(packEdgeKey<N>(over, k));
        CHECK_THROWS_WITH(packEdgeKeyOrThrow<N>(over), ContainsSubstring("coordinate " + std::to_string(N - 1)));
    }
}

TEMPLATE_TEST_CASE("an edge is clear of the key's limits only with every base coordinate strictly inside them",
                   "[coxeter][key]", (std::integral_constant<int, 2>), (std::integral_constant<int, 6>),
                   (std::integral_constant<int, 8>))
{
    constexpr int N = TestType::value;
    Edge<N> e{};
    e.mask = 1;
    CHECK(edgeClearOfKeyLimits<N>(e));
    for (int i = 0; i < N; ++i)
    {
        Edge<N> at = e;
        at.base.c[i] = static_cast<std::int32_t>(edgeKeyMaxCoordinate<N>());
        CHECK_FALSE(edgeClearOfKeyLimits<N>(at));
        at.base.c[i] = static_cast<std::int32_t>(edgeKeyMaxCoordinate<N>() - 1);
        CHECK(edgeClearOfKeyLimits<N>(at));
        at.base.c[i] = static_cast<std::int32_t>(edgeKeyMinCoordinate<N>());
        CHECK_FALSE(edgeClearOfKeyLimits<N>(at));
        at.base.c[i] = static_cast<std::int32_t>(edgeKeyMinCoordinate<N>() + 1);
        CHECK(edgeClearOfKeyLimits<N>(at));
    }
}

TEST_CASE("edge keys of neighbouring edges differ and hash apart", "[coxeter][key]")
{
    std::mt19937 rng(77);
    std::set<std::pair<std::uint64_t, std::uint64_t>> keys;
    std::set<std::uint64_t> hashes;
    for (int trial = 0; trial < 5000; ++trial)
    {
        const Edge<6> e = randomEdge<6>(rng, 3);
        const EdgeKey k = packEdgeKeyOrThrow<6>(e);
        keys.insert({k.hi, k.lo});
        hashes.insert(hashEdgeKey(k));
    }
    CHECK(hashes.size() == keys.size());
}
