// A closed lumpy RBF surface around the unit cube's centre, and bitwise comparison of point
// arrays, for the GPU tests that compare a device stage with the CPU's.
#ifndef OMPL_INFEAS_TESTS_BUMP_RBF_H
#define OMPL_INFEAS_TESTS_BUMP_RBF_H

#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "ompl_infeas/manifold/implicit_function.h"

namespace test_support
{
    /// A positive bump of four centres near the cube's centre (fresh from \e rng) inside a
    /// negative bias: a closed surface of radius about 0.4.
    inline ompl_infeas::manifold::RbfFunction bump(int n, std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> jitter(-0.04, 0.04), weight(0.6, 1.0);
        Eigen::MatrixXd sv(4, n);
        Eigen::VectorXd coefficients(4);
        for (int s = 0; s < 4; ++s)
        {
            for (int i = 0; i < n; ++i)
                sv(s, i) = 0.5 + jitter(rng);
            coefficients(s) = weight(rng);
        }
        return ompl_infeas::manifold::RbfFunction(sv, coefficients, 6.0, -0.9);
    }

    /// A closed surface around the centre with \e count support vectors, as a trained manifold
    /// has: a bump of four centres plus small random terms all over the cube.
    inline ompl_infeas::manifold::RbfFunction lumpyBump(int n, int count, std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> u(0.0, 1.0), jitter(-0.04, 0.04), small(-0.02, 0.02);
        Eigen::MatrixXd sv(count, n);
        Eigen::VectorXd coefficients(count);
        for (int s = 0; s < count; ++s)
        {
            for (int i = 0; i < n; ++i)
                sv(s, i) = s < 4 ? 0.5 + jitter(rng) : u(rng);
            coefficients(s) = s < 4 ? 0.8 : small(rng);
        }
        return ompl_infeas::manifold::RbfFunction(sv, coefficients, 6.0, -0.9);
    }

    /// True when both arrays hold the same doubles bit for bit.
    inline bool sameBits(const std::vector<double> &a, const std::vector<double> &b)
    {
        return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
    }
}  // namespace test_support

#endif
