#ifndef OMPL_INFEAS_CORE_PORTABLE_TRIG_H
#define OMPL_INFEAS_CORE_PORTABLE_TRIG_H

/// \file
/// \brief sin(x) and cos(x) from additions and multiplications only, so that forward kinematics
/// on the CPU and in the CUDA kernels gives the same double for the same joint value (glibc's and
/// CUDA's sin and cos differ in the last bit for some inputs; a certification verdict or a
/// collision at a margin of that order would then differ). The same rule as portable_exp.h: the
/// kernels are built with --fmad=false, the host without FMA contraction.
/// Accuracy: within 2 ulp of glibc's sin and cos for |x| <= 1e5 (tests/unit/test_portable_trig.cpp);
/// beyond that, far outside any joint's range, the library's own functions.

#include <cmath>

#include "ompl_infeas/core/host_device.h"

namespace ompl_infeas
{
    namespace detail
    {
        /// sin(r) and cos(r) for |r| <= pi/4 (and a little more): their Taylor series to the
        /// terms of degree 17 and 16, whose next terms are below 1e-17 there.
        OMPL_INFEAS_HD inline void sinCosReduced(double r, double &s, double &c)
        {
            const double r2 = r * r;
            const double sinTail =
                -0.16666666666666666 +
                r2 * (0.008333333333333333 +
                      r2 * (-0.0001984126984126984 +
                            r2 * (2.7557319223985893e-06 +
                                  r2 * (-2.505210838544172e-08 +
                                        r2 * (1.6059043836821613e-10 +
                                              r2 * (-7.647163731819816e-13 + r2 * 2.8114572543455206e-15))))));
            s = r + r * r2 * sinTail;
            const double cosTail =
                0.041666666666666664 +
                r2 * (-0.001388888888888889 +
                      r2 * (2.48015873015873e-05 +
                            r2 * (-2.755731922398589e-07 +
                                  r2 * (2.08767569878681e-09 +
                                        r2 * (-1.1470745597729725e-11 + r2 * 4.779477332387385e-14)))));
            c = (1.0 - 0.5 * r2) + r2 * r2 * cosTail;
        }
    }  // namespace detail

    /// \brief s = sin(x), c = cos(x), each within 2 ulp; the same doubles on the CPU and the GPU.
    OMPL_INFEAS_HD inline void portableSinCos(double x, double &s, double &c)
    {
        if (!(fabs(x) <= 1e5))
        {
            s = sin(x);  // NaN, infinities and angles no joint has: the library's
            c = cos(x);
            return;
        }
        // x = k pi/2 + r, |r| <= pi/4. pi/2 is split in three (Cody and Waite): the first two
        // parts have 33 significant bits, so k times them is exact for |k| < 2^20.
        const double twoOverPi = 0.6366197723675814;
        const double halfPi1 = 1.5707963267341256;
        const double halfPi2 = 6.077100506303966e-11;
        const double halfPi3 = 2.0222662487959506e-21;
        const double k = floor(x * twoOverPi + 0.5);
        const double r = ((x - k * halfPi1) - k * halfPi2) - k * halfPi3;
        double sr, cr;
        detail::sinCosReduced(r, sr, cr);
        const long long quadrant = static_cast<long long>(k) & 3;
        switch (quadrant)
        {
            case 0:
                s = sr;
                c = cr;
                break;
            case 1:
                s = cr;
                c = -sr;
                break;
            case 2:
                s = -sr;
                c = -cr;
                break;
            default:
                s = -cr;
                c = sr;
                break;
        }
    }

    /// \brief float: the library's own (float kinematics is for benchmarks only).
    OMPL_INFEAS_HD inline void portableSinCos(float x, float &s, float &c)
    {
        s = sinf(x);
        c = cosf(x);
    }
}  // namespace ompl_infeas

#endif
