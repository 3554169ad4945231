// portableExp against the host's exp: within 2 ulp everywhere, exact at 0, right at the edges.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/core/portable_exp.h"

namespace
{
    // Distance in units in the last place between two finite positive doubles.
    std::int64_t ulps(double a, double b)
    {
        std::int64_t ia, ib;
        std::memcpy(&ia, &a, sizeof a);
        std::memcpy(&ib, &b, sizeof b);
        return ia > ib ? ia - ib : ib - ia;
    }
}  // namespace

TEST_CASE("portableExp is within 2 ulp of exp over the whole range", "[core][exp]")
{
    std::mt19937_64 rng(5);
    std::int64_t worst = 0;
    double worstAt = 0.0;
    auto check = [&](double x) {
        const double expected = std::exp(x), got = ompl_infeas::portableExp(x);
        if (expected == 0.0 || got == 0.0)
        {
            CHECK(std::abs(expected - got) <= std::numeric_limits<double>::denorm_min() * 2);
            return;
        }
        const std::int64_t u = ulps(expected, got);
        if (u > worst)
        {
            worst = u;
            worstAt = x;
        }
    };
    std::uniform_real_distribution<double> all(-745.0, 709.7), kernel(-60.0, 0.0), small(-1e-3, 1e-3);
    for (int i = 0; i < 300000; ++i)
    {
        check(all(rng));
        check(kernel(rng));  // where the RBF kernel lives: exp(-gamma d^2)
        check(small(rng));
    }
    INFO("worst " << worst << " ulp at " << worstAt);
    CHECK(worst <= 2);
}

TEST_CASE("portableExp handles the special values", "[core][exp]")
{
    using ompl_infeas::portableExp;
    CHECK(portableExp(0.0) == 1.0);
    CHECK(portableExp(-0.0) == 1.0);
    CHECK(std::isnan(portableExp(std::nan(""))));
    CHECK(portableExp(std::numeric_limits<double>::infinity()) == std::numeric_limits<double>::infinity());
    CHECK(portableExp(-std::numeric_limits<double>::infinity()) == 0.0);
    CHECK(portableExp(710.0) == std::numeric_limits<double>::infinity());
    CHECK(portableExp(-746.0) == 0.0);
    CHECK(std::isfinite(portableExp(709.78)));
    CHECK(portableExp(-740.0) > 0.0);  // subnormal, not flushed
    CHECK(std::abs(portableExp(1.0) - 2.718281828459045) <= 4.5e-16);
}
