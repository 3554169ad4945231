// The search over shifted levels after a refused certification (planner/level_search.h): which
// way it moves, how far, and when it gives up.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include "ompl_infeas/planner/level_search.h"

using ompl_infeas::detail::LevelSearch;
using Catch::Matchers::WithinAbs;

TEST_CASE("failures inside the surface move the level outside, by the step times the deepest", "[level_search]")
{
    LevelSearch search(1.5);
    CHECK(search.shift() == 0.0);
    // M > 0 at the failures: the level M = -s with s > 0, the bias raised by s.
    REQUIRE(search.refused({0.1, 0.33, 0.2}));
    CHECK_THAT(search.shift(), WithinAbs(0.495, 1e-12));
    // Still short (the traced function M + s positive at the new failures): further again.
    REQUIRE(search.refused({0.02, 0.1}));
    CHECK_THAT(search.shift(), WithinAbs(0.645, 1e-12));
}

TEST_CASE("failures outside move the level inside: the bias goes down", "[level_search]")
{
    LevelSearch search(2.0);
    REQUIRE(search.refused({-0.05, -0.1}));
    CHECK_THAT(search.shift(), WithinAbs(-0.2, 1e-12));
}

TEST_CASE("too far brackets the level: the next is the midpoint, and never beyond it", "[level_search]")
{
    LevelSearch search(1.5);
    REQUIRE(search.refused({0.2}));  // shift 0.3
    // Failures now on the other side of the traced level: 0.3 was too far.
    REQUIRE(search.refused({-0.01, -0.02}));
    CHECK_THAT(search.shift(), WithinAbs(0.15, 1e-12));
    // Short at 0.15 by 0.05: 0.15 + 0.075 reaches the bracket's midpoint (0.225).
    REQUIRE(search.refused({0.05}));
    CHECK_THAT(search.shift(), WithinAbs(0.225, 1e-12));
    // Free vertices at 0.225: between 0.15 and 0.225, a band wider than the 0.05 chords.
    REQUIRE(search.tooFar());
    CHECK_THAT(search.shift(), WithinAbs(0.1875, 1e-12));
}

TEST_CASE("a bracket narrower than the failures were deep ends the search", "[level_search]")
{
    // As on the UR5 5-DoF ball, seed 4: 0.15 deep at M = 0, free vertices at M = -0.23 and at
    // M = -0.115; the band is thinner than the chords.
    LevelSearch search(1.5);
    REQUIRE(search.refused({0.15, 0.1}));
    CHECK_THAT(search.shift(), WithinAbs(0.225, 1e-12));
    REQUIRE(search.tooFar());  // 0.225 wide: worth the midpoint
    CHECK_THAT(search.shift(), WithinAbs(0.1125, 1e-12));
    CHECK_FALSE(search.tooFar());  // 0.1125 wide, narrower than 0.15
}

TEST_CASE("failures on both sides, or none, end the search", "[level_search]")
{
    LevelSearch mixed;
    CHECK_FALSE(mixed.refused({0.1, -0.1}));
    CHECK(mixed.shift() == 0.0);

    LevelSearch none;
    CHECK_FALSE(none.refused({}));
    // No direction yet: free vertices at the first level say nothing about a shift.
    CHECK_FALSE(none.tooFar());

    LevelSearch later;
    REQUIRE(later.refused({0.2}));
    CHECK_FALSE(later.refused({0.1, -0.1}));
}
