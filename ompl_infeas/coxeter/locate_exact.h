#ifndef OMPL_INFEAS_COXETER_LOCATE_EXACT_H
#define OMPL_INFEAS_COXETER_LOCATE_EXACT_H

/// \file
/// \brief Exact location of a rational lattice point y = s / d (integers s_i, d > 0): the
/// smallest simplex holding it, found with integer arithmetic only, so ties are decided exactly.
/// Batch triangulation uses it to find the coarse simplex of a fine simplex (the barycenter of
/// fine vertices a, b, c is (a + b + c) / 3 in fine coordinates, (a + b + c) / (3k) in coarse).

#include <cstdint>

#include "ompl_infeas/coxeter/simplex.h"

namespace ompl_infeas::coxeter
{
    template <int N>
    OMPL_INFEAS_HD inline void locateExact(const std::int64_t *s, std::int64_t d, Simplex<N> &out)
    {
        std::int64_t r[N + 1];
        for (int i = 0; i < N; ++i)
        {
            std::int64_t q = s[i] / d;
            std::int64_t rem = s[i] - q * d;
            if (rem < 0)  // floor division
            {
                --q;
                rem += d;
            }
            out.base.c[i] = static_cast<std::int32_t>(q);
            r[i] = rem;
        }
        r[N] = 0;
        partitionByFraction<N, std::int64_t>(r, 0, out);
    }
}  // namespace ompl_infeas::coxeter

#endif
