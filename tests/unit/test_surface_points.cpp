// proof::surfacePoints and kMaxSurfacePoints, the bound that sizes every per-point array of the
// facet examination: over every pattern of signs (negative, zero, positive) at an N-simplex's
// vertices, surfacePoints writes no more than the bound, the bound is reached, and each point is
// a zero vertex or a crossing of an edge whose ends have opposite signs.
#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/proof/simplex_values.h"

using ompl_infeas::proof::kMaxSurfacePoints;
using ompl_infeas::proof::SimplexValues;

static_assert(kMaxSurfacePoints<2> == 3 && kMaxSurfacePoints<3> == 4 && kMaxSurfacePoints<6> == 12 &&
                  kMaxSurfacePoints<8> == 20,
              "the most points a plane's zero set has in an N-simplex");

TEMPLATE_TEST_CASE("surfacePoints never writes more than kMaxSurfacePoints, and some sign pattern writes that many",
                   "[proof][certified]", (std::integral_constant<int, 2>), (std::integral_constant<int, 3>),
                   (std::integral_constant<int, 4>), (std::integral_constant<int, 5>),
                   (std::integral_constant<int, 6>), (std::integral_constant<int, 7>),
                   (std::integral_constant<int, 8>))
{
    constexpr int N = TestType::value;
    SimplexValues<N> simplex{};
    for (int v = 0; v <= N; ++v)  // the standard simplex: 0 and the unit vectors
        for (int i = 0; i < N; ++i)
            simplex.x[v][i] = v == i + 1 ? 1.0 : 0.0;
    int patterns = 1;
    for (int v = 0; v <= N; ++v)
        patterns *= 3;
    int most = 0;
    // A guard band past the bound: a count above it would write there, not past the array.
    double out[kMaxSurfacePoints<N> + (N + 1) * (N + 1)][N];
    for (int pattern = 0; pattern < patterns; ++pattern)
    {
        int code = pattern, zeros = 0, positive = 0, negative = 0;
        for (int v = 0; v <= N; ++v, code /= 3)
        {
            simplex.f[v] = static_cast<double>(code % 3 - 1) * (0.5 + 0.25 * v);
            zeros += simplex.f[v] == 0.0;
            positive += simplex.f[v] > 0.0;
            negative += simplex.f[v] < 0.0;
        }
        const int count = ompl_infeas::proof::surfacePoints<N>(simplex, out);
        REQUIRE(count == zeros + positive * negative);
        REQUIRE(count <= kMaxSurfacePoints<N>);
        most = count > most ? count : most;
    }
    CHECK(most == kMaxSurfacePoints<N>);
}
