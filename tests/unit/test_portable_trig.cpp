// portableSinCos against the host's sin and cos: within 2 ulp wherever a joint angle can be,
// exact at 0, and the library's own beyond its range.
#include <cmath>
#include <limits>
#include <random>

#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/core/portable_trig.h"

namespace
{
    // |got - expected| in units of the spacing of doubles at expected.
    double ulpsFrom(double expected, double got)
    {
        const double e = std::abs(expected);
        const double spacing = std::nextafter(e, std::numeric_limits<double>::infinity()) - e;
        return std::abs(got - expected) / spacing;
    }
}  // namespace

TEST_CASE("portableSinCos is within 2 ulp of sin and cos", "[core][trig]")
{
    std::mt19937_64 rng(11);
    double worst = 0.0, worstAt = 0.0;
    auto check = [&](double x) {
        double s = 0.0, c = 0.0;
        ompl_infeas::portableSinCos(x, s, c);
        for (const double u : {ulpsFrom(std::sin(x), s), ulpsFrom(std::cos(x), c)})
            if (u > worst)
            {
                worst = u;
                worstAt = x;
            }
    };
    std::uniform_real_distribution<double> joints(-20.0, 20.0), far(-1e5, 1e5), unit(-1.0, 1.0);
    for (int i = 0; i < 400000; ++i)
    {
        check(joints(rng));
        check(far(rng));
        // Next to the multiples of pi/2, where one of the two is near zero and the reduction
        // must keep every bit.
        const double k = std::floor(joints(rng) * 10.0);
        check(k * 1.5707963267948966 + unit(rng) * 1e-12);
    }
    INFO("worst " << worst << " ulp at " << worstAt);
    CHECK(worst <= 2.0);
}

TEST_CASE("portableSinCos handles zero, signs and values out of its range", "[core][trig]")
{
    double s = 1.0, c = 0.0;
    ompl_infeas::portableSinCos(0.0, s, c);
    CHECK(s == 0.0);
    CHECK(c == 1.0);
    ompl_infeas::portableSinCos(-0.5, s, c);
    double s2 = 0.0, c2 = 0.0;
    ompl_infeas::portableSinCos(0.5, s2, c2);
    CHECK(s == -s2);  // odd and even, bit for bit
    CHECK(c == c2);
    ompl_infeas::portableSinCos(std::nan(""), s, c);
    CHECK(std::isnan(s));
    CHECK(std::isnan(c));
    ompl_infeas::portableSinCos(3e7, s, c);
    CHECK(s == std::sin(3e7));
    CHECK(c == std::cos(3e7));
}
