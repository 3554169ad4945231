#ifndef OMPL_INFEAS_TRACING_BOUNDS_TEST_H
#define OMPL_INFEAS_TRACING_BOUNDS_TEST_H

#include "ompl_infeas/coxeter/lattice_map.h"
#include "ompl_infeas/tracing/manifold_tracer.h"

namespace ompl_infeas::tracing
{
    /// \brief The bounds box and the box grown by one simplex of \e map (per axis), with the
    /// two tests tracing applies to a crossing edge (x0, x1): does it reach outside the bounds,
    /// and does it lie wholly beyond the margin (then it is kept but not followed).
    template <int N>
    struct BoundsTest
    {
        double lower[N], upper[N], outerLower[N], outerUpper[N];

        BoundsTest(const BoundsBox &bounds, const coxeter::LatticeMap<N> &map)
        {
            double margin[N];
            coxeter::simplexExtent<N>(map, margin);
            for (int i = 0; i < N; ++i)
            {
                lower[i] = bounds.lower(i);
                upper[i] = bounds.upper(i);
                outerLower[i] = lower[i] - margin[i];
                outerUpper[i] = upper[i] + margin[i];
            }
        }

        static bool outside(const double *x, const double *lo, const double *hi)
        {
            for (int i = 0; i < N; ++i)
                if (x[i] < lo[i] || x[i] > hi[i])
                    return true;
            return false;
        }

        bool reachesOutside(const double *x0, const double *x1) const
        {
            return outside(x0, lower, upper) || outside(x1, lower, upper);
        }

        bool beyondMargin(const double *x0, const double *x1) const
        {
            return outside(x0, outerLower, outerUpper) && outside(x1, outerLower, outerUpper);
        }
    };
}  // namespace ompl_infeas::tracing

#endif
