// proof::facetOwnership, the rule by which the CPU's facet walk and the device's edge examination
// count each facet of a surface once: on a plane's crossing edges in a box of the lattice, every
// full simplex reached from a traced edge is owned by exactly one of them, its least traced
// crossing edge as found here from the simplex's own edges; an edge whose key cannot be packed
// is reported, not guessed.
#include <algorithm>
#include <map>
#include <vector>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "coxeter_test_support.h"
#include "ompl_infeas/coxeter/edge_key_check.h"
#include "ompl_infeas/coxeter/queries.h"
#include "ompl_infeas/proof/facet_ownership.h"

using namespace coxeter_test;
using ompl_infeas::proof::facetOwnership;
using ompl_infeas::proof::Ownership;
using ompl_infeas::proof::OwnershipAnswer;

namespace
{
    // A plane in lattice coordinates, with generic weights so that no vertex lies on it.
    template <int N>
    double plane(const Vertex<N> &v)
    {
        const double w[] = {0.37, -0.61, 0.23, 0.83, -0.29, 0.47};
        double f = 0.1234;
        for (int i = 0; i < N; ++i)
            f += w[i] * v.c[i];
        return f;
    }

    // A simplex named by its vertex set, not by its canonical form (coxeter_test::flat): two
    // spellings of one simplex must not hide a second owner.
    template <int N>
    std::vector<int> sortedVertices(const Vertex<N> (&u)[N + 1])
    {
        std::vector<std::vector<int>> vs;
        for (int j = 0; j <= N; ++j)
            vs.emplace_back(u[j].c, u[j].c + N);
        std::sort(vs.begin(), vs.end());
        std::vector<int> out;
        for (const auto &v : vs)
            out.insert(out.end(), v.begin(), v.end());
        return out;
    }
}  // namespace

TEMPLATE_TEST_CASE("each full simplex reached from a traced edge has exactly one owner, its least traced crossing edge",
                   "[proof][ownership]", (std::integral_constant<int, 2>), (std::integral_constant<int, 3>),
                   (std::integral_constant<int, 4>))
{
    constexpr int N = TestType::value;
    constexpr int R = N == 2 ? 6 : 3;
    // Traced: every crossing edge whose base lies in the box [-R, R]^N; simplices at the box's
    // rim also have crossing edges that are not traced, which must not own anything.
    std::vector<EdgeKey> traced;
    Vertex<N> base{};
    for (int i = 0; i < N; ++i)
        base.c[i] = -R;
    for (;;)
    {
        for (PartMask mask = 1; mask < (1u << N); ++mask)
        {
            const Edge<N> e{base, mask};
            if (ompl_infeas::tracing::crosses(plane<N>(e.base), plane<N>(edgeEnd<N>(e))))
                traced.push_back(packEdgeKeyOrThrow<N>(e));
        }
        int i = 0;
        while (i < N && base.c[i] == R)
            base.c[i++] = -R;
        if (i == N)
            break;
        ++base.c[i];
    }
    std::sort(traced.begin(), traced.end());
    REQUIRE(traced.size() > 20);

    std::map<std::vector<int>, int> owners;     // simplex -> how many traced edges claimed it
    std::map<std::vector<int>, EdgeKey> owner;  // simplex -> the edge that claimed it
    for (const EdgeKey &key : traced)
        forEachFullCoface<N>(unpackEdgeKey<N>(key), [&](const Simplex<N> &s) {
            Vertex<N> u[N + 1];
            fullSimplexVertices<N>(s, u);
            double f[N + 1];
            for (int j = 0; j <= N; ++j)
                f[j] = plane<N>(u[j]);
            const OwnershipAnswer<N> a = facetOwnership<N>(s, u, f, key, traced.data(), traced.size());
            REQUIRE(a.ownership != Ownership::Unkeyable);
            const std::vector<int> id = sortedVertices<N>(u);
            int &count = owners[id];
            if (a.ownership == Ownership::Owned)
            {
                ++count;
                owner[id] = key;
            }

            // The oracle: the least traced key among the simplex's own crossing edges.
            bool any = false;
            EdgeKey least{};
            forEachEdge<N>(s, [&](const Edge<N> &e) {
                if (!ompl_infeas::tracing::crosses(plane<N>(e.base), plane<N>(edgeEnd<N>(e))))
                    return;
                const EdgeKey k = packEdgeKeyOrThrow<N>(e);
                if (!std::binary_search(traced.begin(), traced.end(), k))
                    return;
                if (!any || k < least)
                    least = k;
                any = true;
            });
            REQUIRE(any);  // key itself crosses and is traced
            CHECK((a.ownership == Ownership::Owned) == (least == key));
        });
    std::size_t once = 0;
    for (const auto &[id, count] : owners)
    {
        INFO("a simplex claimed by " << count << " traced edges");
        CHECK(count == 1);
        once += count == 1 ? 1 : 0;
    }
    CHECK(once == owners.size());
    CHECK(owners.size() > traced.size() / 2);
}

TEST_CASE("a crossing edge beyond the key's range makes ownership unkeyable, named for the error", "[proof][ownership]")
{
    constexpr int N = 5;  // keys of 24-bit coordinates, so one past the range is still an int32
    Simplex<N> s{};
    for (int i = 0; i < N; ++i)
        s.base.c[i] = static_cast<std::int32_t>(edgeKeyMaxCoordinate<N>());
    s.dim = N;
    for (int p = 0; p <= N; ++p)
        s.parts[p] = static_cast<PartMask>(1u << p);  // u_1 = u_0 + e_0 leaves the range
    Vertex<N> u[N + 1];
    fullSimplexVertices<N>(s, u);
    const double f[N + 1] = {1.0, 1.0, -1.0, -1.0, -1.0, -1.0};  // crossings from u_0 and from u_1
    const EdgeKey inRange = packEdgeKeyOrThrow<N>(Edge<N>{u[0], static_cast<PartMask>(s.parts[0] | s.parts[1])});
    const OwnershipAnswer<N> a = facetOwnership<N>(s, u, f, inRange, &inRange, 1);
    REQUIRE(a.ownership == Ownership::Unkeyable);
    CHECK(a.unkeyable.base == u[1]);
    CHECK_THROWS_WITH(packEdgeKeyOrThrow<N>(a.unkeyable), Catch::Matchers::ContainsSubstring("coordinate 0"));

    // The same simplex one step inside the range: the least traced crossing edge owns it.
    for (int i = 0; i < N; ++i)
        s.base.c[i] -= 1;
    fullSimplexVertices<N>(s, u);
    std::vector<EdgeKey> crossing;
    int pair = 0;  // forEachEdge's order: (0,1), (0,2), ..., (1,2), ...
    std::vector<std::pair<int, int>> pairs;
    for (int va = 0; va < N; ++va)
        for (int vb = va + 1; vb <= N; ++vb)
            pairs.emplace_back(va, vb);
    forEachEdge<N>(s, [&](const Edge<N> &e) {
        const auto [va, vb] = pairs[pair++];
        if ((f[va] > 0.0) != (f[vb] > 0.0))
            crossing.push_back(packEdgeKeyOrThrow<N>(e));
    });
    REQUIRE(crossing.size() == 8);
    std::sort(crossing.begin(), crossing.end());
    for (const EdgeKey &k : crossing)
        CHECK((facetOwnership<N>(s, u, f, k, crossing.data(), crossing.size()).ownership == Ownership::Owned) ==
              (k == crossing.front()));
    // Untraced crossing edges own nothing and hide nothing: with only the largest traced, it owns.
    CHECK(facetOwnership<N>(s, u, f, crossing.back(), &crossing.back(), 1).ownership == Ownership::Owned);
}
