#ifndef OMPL_INFEAS_TRACING_CROSSING_H
#define OMPL_INFEAS_TRACING_CROSSING_H

/// \file
/// \brief The edge intersection rule shared by tracing, batch triangulation and the kernels.

#include "ompl_infeas/core/host_device.h"

namespace ompl_infeas::tracing
{
    /// \brief An edge with end values f0, f1 crosses M = 0 when the signs differ or one value is
    /// exactly zero (GUDHI's convention: its interpolation weights lie in [0, 1]); two exact
    /// zeros count as a crossing too.
    OMPL_INFEAS_HD inline bool crosses(double f0, double f1)
    {
        return (f0 <= 0.0 && f1 >= 0.0) || (f0 >= 0.0 && f1 <= 0.0);
    }

    /// \brief The linear interpolation x0 + t (x1 - x0), t = f0 / (f0 - f1) (t = 1/2 for two
    /// zeros), of a crossing edge.
    template <int N>
    OMPL_INFEAS_HD inline void crossingPoint(const double *x0, const double *x1, double f0, double f1, double *point)
    {
        const double t = f0 == f1 ? 0.5 : f0 / (f0 - f1);
        for (int i = 0; i < N; ++i)
            point[i] = x0[i] + t * (x1[i] - x0[i]);
    }
}  // namespace ompl_infeas::tracing

#endif
