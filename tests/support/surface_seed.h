// A seed on the zero set of a function that is positive at the unit cube's centre and negative
// towards the cube's +x face, for the GPU subdivision test and benchmark.
#ifndef OMPL_INFEAS_TESTS_SURFACE_SEED_H
#define OMPL_INFEAS_TESTS_SURFACE_SEED_H

#include <Eigen/Core>

#include "ompl_infeas/manifold/implicit_function.h"

namespace test_support
{
    /// The point of M = 0 on the segment from the centre to the middle of the +x face, by
    /// bisection (one row).
    inline Eigen::MatrixXd seedAlongFirstAxis(const ompl_infeas::manifold::ImplicitFunction &f, int n)
    {
        Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.5);
        double lo = 0.5, hi = 1.0;
        for (int i = 0; i < 80; ++i)
        {
            q(0) = 0.5 * (lo + hi);
            (f.value(q) > 0.0 ? lo : hi) = q(0);
        }
        q(0) = lo;
        return q.transpose();
    }
}  // namespace test_support

#endif
