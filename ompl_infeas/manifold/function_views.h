#ifndef OMPL_INFEAS_MANIFOLD_FUNCTION_VIEWS_H
#define OMPL_INFEAS_MANIFOLD_FUNCTION_VIEWS_H

/// \file
/// \brief The implicit functions M(q) as plain views over arrays, with evaluation code shared by
/// the CPU backend and the CUDA kernels. The owning host classes are in implicit_function.h.

#include <cmath>

#include "ompl_infeas/core/host_device.h"
#include "ompl_infeas/core/portable_exp.h"

namespace ompl_infeas::manifold
{
    /// \brief M(q) = |q - c|^2 - r^2: negative inside the sphere.
    struct SphereView
    {
        const double *centre;
        double radiusSquared;
        int dimension;
    };

    /// \brief M(q) = sum_i a_i exp(-gamma |q - x_i|^2) + b: an RBF-SVM decision function with
    /// support vectors x_i (row-major, count x dimension), dual coefficients a_i (label times
    /// alpha), kernel width gamma and bias b.
    struct RbfView
    {
        const double *supportVectors;
        const double *coefficients;
        int count;
        int dimension;
        double gamma;
        double bias;
    };

    /// \brief |q - x|^2 over n coordinates.
    OMPL_INFEAS_HD inline double squaredDistance(const double *q, const double *x, int n)
    {
        double d2 = 0.0;
        for (int i = 0; i < n; ++i)
        {
            const double d = q[i] - x[i];
            d2 += d * d;
        }
        return d2;
    }

    OMPL_INFEAS_HD inline double evaluate(const SphereView &f, const double *q)
    {
        return squaredDistance(q, f.centre, f.dimension) - f.radiusSquared;
    }

    /// \brief Value and gradient (2 (q - c)) of the sphere function.
    OMPL_INFEAS_HD inline double evaluate(const SphereView &f, const double *q, double *gradient)
    {
        for (int i = 0; i < f.dimension; ++i)
            gradient[i] = 2.0 * (q[i] - f.centre[i]);
        return evaluate(f, q);
    }

    OMPL_INFEAS_HD inline double evaluate(const RbfView &f, const double *q)
    {
        double sum = f.bias;
        for (int s = 0; s < f.count; ++s)
        {
            const double *x = f.supportVectors + static_cast<long>(s) * f.dimension;
            sum += f.coefficients[s] * portableExp(-f.gamma * squaredDistance(q, x, f.dimension));
        }
        return sum;
    }

    /// \brief Value and gradient, sum_i -2 gamma a_i exp(-gamma |q - x_i|^2) (q - x_i).
    OMPL_INFEAS_HD inline double evaluate(const RbfView &f, const double *q, double *gradient)
    {
        for (int i = 0; i < f.dimension; ++i)
            gradient[i] = 0.0;
        double sum = f.bias;
        for (int s = 0; s < f.count; ++s)
        {
            const double *x = f.supportVectors + static_cast<long>(s) * f.dimension;
            const double term = f.coefficients[s] * portableExp(-f.gamma * squaredDistance(q, x, f.dimension));
            sum += term;
            for (int i = 0; i < f.dimension; ++i)
                gradient[i] += -2.0 * f.gamma * term * (q[i] - x[i]);
        }
        return sum;
    }
}  // namespace ompl_infeas::manifold

#endif
