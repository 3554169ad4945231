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

    /// \brief The bump each local patch adds (proof/level_patches.h).
    enum class PatchShape : int
    {
        /// exp(-patchGamma |q - p|^2): never zero, so a patch moves the whole surface a little.
        Gaussian = 0,
        /// Wendland's (1 - t)^(l+1) ((l+1) t + 1) for t = sqrt(patchGamma) |q - p| < 1, else 0,
        /// with l = dimension / 2 + 2 (positive definite in that dimension, twice differentiable):
        /// a patch leaves the function exactly unchanged farther than 1 / sqrt(patchGamma).
        Wendland = 1,
    };

    /// \brief M(q) = sum_i a_i exp(-gamma |q - x_i|^2) + sum_j c_j phi(|q - p_j|) + b: an RBF-SVM
    /// decision function with support vectors x_i (row-major, count x dimension), dual
    /// coefficients a_i (label times alpha), kernel width gamma and bias b, plus patchCount local
    /// patches p_j, bumps phi of width patchGamma and shape patchShape (proof/level_patches.h),
    /// stored after the support vectors in the same two arrays: count + patchCount rows of
    /// supportVectors and coefficients.
    struct RbfView
    {
        const double *supportVectors;
        const double *coefficients;
        int count;
        int dimension;
        double gamma;
        double bias;
        int patchCount;
        double patchGamma;
        PatchShape patchShape;
    };

    /// \brief The rows of a view's arrays: its support vectors and its patches.
    OMPL_INFEAS_HD inline int centreCount(const RbfView &f)
    {
        return f.count + f.patchCount;
    }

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

    /// \brief \e sum plus, over rows [first, last) of a view's arrays, a_s exp(-g |q - x_s|^2),
    /// added in row order (so that the CPU and the GPU round alike); when \e gradient is not null
    /// the terms' gradients are added to it.
    OMPL_INFEAS_HD inline double rbfTerms(const RbfView &f, const double *q, int first, int last, double g,
                                          double sum, double *gradient)
    {
        for (int s = first; s < last; ++s)
        {
            const double *x = f.supportVectors + static_cast<long>(s) * f.dimension;
            const double term = f.coefficients[s] * portableExp(-g * squaredDistance(q, x, f.dimension));
            sum += term;
            if (gradient != nullptr)
                for (int i = 0; i < f.dimension; ++i)
                    gradient[i] += -2.0 * g * term * (q[i] - x[i]);
        }
        return sum;
    }

    /// \brief Wendland's exponent l for a dimension (PatchShape::Wendland).
    OMPL_INFEAS_HD inline int wendlandExponent(int dimension)
    {
        return dimension / 2 + 2;
    }

    /// \brief s^e by repeated multiplication, in one order on the CPU and the GPU.
    OMPL_INFEAS_HD inline double powerOf(double s, int e)
    {
        double p = 1.0;
        for (int k = 0; k < e; ++k)
            p *= s;
        return p;
    }

    /// \brief Wendland's bump at t = sqrt(t2) (0 for t2 >= 1), and in \e slope, when not null,
    /// the factor k with d phi / dq = -k (q - p) per unit patchGamma: (l+1)(l+2) (1 - t)^l.
    OMPL_INFEAS_HD inline double wendlandBump(double t2, int dimension, double *slope)
    {
        if (!(t2 < 1.0))
        {
            if (slope != nullptr)
                *slope = 0.0;
            return 0.0;
        }
        const int l = wendlandExponent(dimension);
        const double t = sqrt(t2);  // correctly rounded on both sides, so the two agree
        const double s = 1.0 - t;
        const double sl = powerOf(s, l);
        if (slope != nullptr)
            *slope = static_cast<double>((l + 1) * (l + 2)) * sl;
        return sl * s * (static_cast<double>(l + 1) * t + 1.0);
    }

    /// \brief \e sum plus the patches' terms, rows [count, count + patchCount), in row order;
    /// their gradients are added to \e gradient when it is not null.
    OMPL_INFEAS_HD inline double patchTerms(const RbfView &f, const double *q, double sum, double *gradient)
    {
        if (f.patchShape == PatchShape::Gaussian)
            return rbfTerms(f, q, f.count, centreCount(f), f.patchGamma, sum, gradient);
        for (int s = f.count; s < centreCount(f); ++s)
        {
            const double *x = f.supportVectors + static_cast<long>(s) * f.dimension;
            const double t2 = f.patchGamma * squaredDistance(q, x, f.dimension);
            double slope = 0.0;
            sum += f.coefficients[s] * wendlandBump(t2, f.dimension, gradient != nullptr ? &slope : nullptr);
            if (gradient != nullptr && slope != 0.0)
                for (int i = 0; i < f.dimension; ++i)
                    gradient[i] += -f.patchGamma * f.coefficients[s] * slope * (q[i] - x[i]);
        }
        return sum;
    }

    OMPL_INFEAS_HD inline double evaluate(const RbfView &f, const double *q)
    {
        const double svm = rbfTerms(f, q, 0, f.count, f.gamma, f.bias, nullptr);
        return patchTerms(f, q, svm, nullptr);
    }

    /// \brief Value and gradient, sum_i -2 gamma a_i exp(-gamma |q - x_i|^2) (q - x_i) and the
    /// patches' alike.
    OMPL_INFEAS_HD inline double evaluate(const RbfView &f, const double *q, double *gradient)
    {
        for (int i = 0; i < f.dimension; ++i)
            gradient[i] = 0.0;
        const double svm = rbfTerms(f, q, 0, f.count, f.gamma, f.bias, gradient);
        return patchTerms(f, q, svm, gradient);
    }
}  // namespace ompl_infeas::manifold

#endif
