// A random RBF of the planner's kind, for the GPU tests and the RBF benchmark.
#ifndef OMPL_INFEAS_TESTS_RANDOM_RBF_H
#define OMPL_INFEAS_TESTS_RANDOM_RBF_H

#include <random>

#include <Eigen/Core>

#include "ompl_infeas/manifold/implicit_function.h"

namespace test_support
{
    /// \e count support vectors uniform in the unit cube of dimension \e n with coefficients
    /// uniform in [-50, 50] (both signs, as a trained SVM has), gamma 6, drawn from \e rng (which
    /// the caller may go on drawing from).
    inline ompl_infeas::manifold::RbfFunction randomRbf(std::mt19937 &rng, int n, int count, double bias)
    {
        std::uniform_real_distribution<double> u(0.0, 1.0), a(-50.0, 50.0);
        Eigen::MatrixXd sv(count, n);
        Eigen::VectorXd coefficients(count);
        for (int s = 0; s < count; ++s)
        {
            for (int i = 0; i < n; ++i)
                sv(s, i) = u(rng);
            coefficients(s) = a(rng);
        }
        return ompl_infeas::manifold::RbfFunction(sv, coefficients, 6.0, bias);
    }
}  // namespace test_support

#endif
