// The matrix game behind multi-pair witnesses (proof/matrix_game.h): the weights it proposes
// against games with known values, and against brute force over a grid of weights.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include <random>

#include "ompl_infeas/proof/matrix_game.h"

using ompl_infeas::proof::guaranteedValue;
using ompl_infeas::proof::maximinWeights;
using Catch::Matchers::WithinAbs;


TEST_CASE("two pairs that cover opposite ends of a piece: the even mix covers all of it", "[matrix_game]")
{
    // Pair 0 penetrates 0.6 - x, pair 1 x - 0.4 on [0, 1]; neither alone covers both ends.
    const double a[] = {0.6, -0.4, -0.4, 0.6};
    double w[2];
    const double value = maximinWeights<4, 4>(a, 2, 2, w);
    CHECK_THAT(w[0], WithinAbs(0.5, 1e-12));
    CHECK_THAT(w[1], WithinAbs(0.5, 1e-12));
    CHECK_THAT(value, WithinAbs(0.1, 1e-12));
    CHECK_THAT(guaranteedValue(a, 2, 2, w), WithinAbs(value, 0.0));
}

TEST_CASE("a dominant pair gets all the weight; a game without a cover has a negative value", "[matrix_game]")
{
    const double dominant[] = {0.5, 0.1, 0.4, -0.2, 0.3, 0.0};
    double w[2];
    CHECK_THAT((maximinWeights<4, 4>(dominant, 3, 2, w)), WithinAbs(0.3, 1e-12));
    CHECK_THAT(w[0], WithinAbs(1.0, 1e-12));
    // Every mix leaves some vertex uncovered: pair 0 misses vertex 1, pair 1 misses vertex 0
    // by more than either covers the other.
    const double uncovered[] = {0.1, -0.5, -0.5, 0.1};
    CHECK((maximinWeights<4, 4>(uncovered, 2, 2, w)) < 0.0);
}

TEST_CASE("random games: the proposed weights are as good as the best on a fine grid", "[matrix_game]")
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> entry(-1.0, 1.0);
    for (int trial = 0; trial < 300; ++trial)
    {
        const int rows = 2 + trial % 11, cols = 3;
        double a[12 * 3];
        for (int i = 0; i < rows * cols; ++i)
            a[i] = entry(rng) * (trial % 2 == 0 ? 1.0 : 1e-4);  // also at millimetre scale
        double w[3];
        const double value = maximinWeights<12, 3>(a, rows, cols, w);
        CHECK(w[0] >= 0.0);
        CHECK(w[1] >= 0.0);
        CHECK(w[2] >= 0.0);
        CHECK_THAT(w[0] + w[1] + w[2], WithinAbs(1.0, 1e-12));
        CHECK_THAT(guaranteedValue(a, rows, cols, w), WithinAbs(value, 0.0));
        double best = -HUGE_VAL;
        const int steps = 200;
        for (int i = 0; i <= steps; ++i)
            for (int j = 0; i + j <= steps; ++j)
            {
                const double g[3] = {double(i) / steps, double(j) / steps, double(steps - i - j) / steps};
                best = std::max(best, guaranteedValue(a, rows, cols, g));
            }
        const double unit = trial % 2 == 0 ? 1.0 : 1e-4;
        CHECK(value >= best - 1e-9 * unit);
    }
}
