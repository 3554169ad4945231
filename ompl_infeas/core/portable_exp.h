#ifndef OMPL_INFEAS_CORE_PORTABLE_EXP_H
#define OMPL_INFEAS_CORE_PORTABLE_EXP_H

/// \file
/// \brief exp(x) from additions, multiplications, floor and ldexp only, so that the CPU backend
/// and the CUDA kernels compute the same double for the same input: libm's exp and CUDA's exp
/// differ in the last bit for some inputs, and the GPU must match the CPU reference exactly (an
/// RBF value that differs in sign near M = 0 changes which edges are traced). Kernels are built
/// with --fmad=false and the host without FMA contraction, so every step rounds identically.
/// Accuracy: within 2 ulp of the correctly rounded result (tests/unit/test_portable_exp.cpp).

#include <cmath>

#include "ompl_infeas/core/host_device.h"

namespace ompl_infeas
{
    OMPL_INFEAS_HD inline double portableExp(double x)
    {
        if (!(x == x))
            return x;  // NaN
        if (x > 709.782712893384)
            return HUGE_VAL;
        if (x < -745.1332191019412)
            return 0.0;
        // x = k ln2 + r with |r| <= ln2 / 2; ln2 split in two (Cody and Waite) so that k * hi is
        // exact for every k in range and r keeps its low bits.
        const double log2e = 1.4426950408889634;
        const double ln2Hi = 6.93147180369123816490e-01;  // ln2 rounded to 32 significant bits
        const double ln2Lo = 1.90821492927058770002e-10;  // ln2 - ln2Hi
        const double k = floor(x * log2e + 0.5);
        const double r = (x - k * ln2Hi) - k * ln2Lo;
        // Taylor series to r^13 / 13!: the rest is below 4.2e-18 relative for |r| <= 0.347.
        double p = 1.6059043836821613e-10;
        p = 2.08767569878681e-09 + r * p;
        p = 2.505210838544172e-08 + r * p;
        p = 2.755731922398589e-07 + r * p;
        p = 2.7557319223985893e-06 + r * p;
        p = 2.48015873015873e-05 + r * p;
        p = 0.0001984126984126984 + r * p;
        p = 0.001388888888888889 + r * p;
        p = 0.008333333333333333 + r * p;
        p = 0.041666666666666664 + r * p;
        p = 0.16666666666666666 + r * p;
        p = 0.5 + r * p;
        p = 1.0 + r * p;
        p = 1.0 + r * p;
        return ldexp(p, static_cast<int>(k));
    }
}  // namespace ompl_infeas

#endif
