#ifndef OMPL_INFEAS_TRACING_REFINE_CROSSING_H
#define OMPL_INFEAS_TRACING_REFINE_CROSSING_H

/// \file
/// \brief Iterative refinement of an intersection point along its edge, shared by the CPU tracer
/// and the CUDA tracer so that both return the same points bit for bit.

#include <cmath>

#include "ompl_infeas/core/host_device.h"

namespace ompl_infeas::tracing
{
    /// \brief Regula falsi on t in [0, 1] along x0 + t (x1 - x0), with the Illinois halving
    /// against stagnation, until |M| <= tolerance or \e iterations evaluations; \e point holds the
    /// last iterate. \e valueAt(point) returns M there. Expects f0 != f1 (the caller keeps the
    /// midpoint of two exact zeros).
    template <int N, class ValueAt>
    OMPL_INFEAS_HD inline void refineCrossing(ValueAt &&valueAt, const double *x0, double f0, const double *x1,
                                              double f1, double tolerance, int iterations, double *point)
    {
        double a = 0.0, b = 1.0, fa = f0, fb = f1;
        int side = 0;
        for (int it = 0; it < iterations; ++it)
        {
            const double t = fa == fb ? 0.5 * (a + b) : (a * fb - b * fa) / (fb - fa);
            for (int i = 0; i < N; ++i)
                point[i] = x0[i] + t * (x1[i] - x0[i]);
            const double ft = valueAt(point);
            if (fabs(ft) <= tolerance)
                return;
            if ((ft < 0.0) == (fa < 0.0))
            {
                a = t;
                fa = ft;
                if (side == -1)
                    fb *= 0.5;
                side = -1;
            }
            else
            {
                b = t;
                fb = ft;
                if (side == 1)
                    fa *= 0.5;
                side = 1;
            }
        }
    }
}  // namespace ompl_infeas::tracing

#endif
