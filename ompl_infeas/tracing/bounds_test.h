#ifndef OMPL_INFEAS_TRACING_BOUNDS_TEST_H
#define OMPL_INFEAS_TRACING_BOUNDS_TEST_H

#include "ompl_infeas/coxeter/lattice_map.h"

namespace ompl_infeas::tracing
{
    /// \brief The bounds box and the box grown by one simplex (per axis), with the two tests
    /// tracing applies to a crossing edge (x0, x1): does it reach outside the bounds, and does
    /// it lie wholly beyond the margin (then it is kept but not followed). Plain data, shared
    /// host/device (the CUDA subdivision kernel takes it by value).
    template <int N>
    struct BoundsTest
    {
        double lower[N], upper[N], outerLower[N], outerUpper[N];

        /// \brief From the box [lower, upper] and the lattice whose simplex is the margin.
        template <class Vector>
        static BoundsTest make(const Vector &lower, const Vector &upper, const coxeter::LatticeMap<N> &map)
        {
            BoundsTest t{};
            double margin[N];
            coxeter::simplexExtent<N>(map, margin);
            for (int i = 0; i < N; ++i)
            {
                t.lower[i] = lower(i);
                t.upper[i] = upper(i);
                t.outerLower[i] = t.lower[i] - margin[i];
                t.outerUpper[i] = t.upper[i] + margin[i];
            }
            return t;
        }

        OMPL_INFEAS_HD static bool outside(const double *x, const double *lo, const double *hi)
        {
            for (int i = 0; i < N; ++i)
                if (x[i] < lo[i] || x[i] > hi[i])
                    return true;
            return false;
        }
        OMPL_INFEAS_HD bool reachesOutside(const double *x0, const double *x1) const
        {
            return outside(x0, lower, upper) || outside(x1, lower, upper);
        }
        OMPL_INFEAS_HD bool beyondMargin(const double *x0, const double *x1) const
        {
            return outside(x0, outerLower, outerUpper) && outside(x1, outerLower, outerUpper);
        }
    };
}  // namespace ompl_infeas::tracing

#endif
