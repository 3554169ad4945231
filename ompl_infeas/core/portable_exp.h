#ifndef OMPL_INFEAS_CORE_PORTABLE_EXP_H
#define OMPL_INFEAS_CORE_PORTABLE_EXP_H

/// \file
/// \brief exp(x) from additions, multiplications and exponent bits only, so that the CPU backend
/// and the CUDA kernels compute the same double for the same input: libm's exp and CUDA's exp
/// differ in the last bit for some inputs, and the GPU must match the CPU reference exactly (an
/// RBF value that differs in sign near M = 0 changes which edges are traced). Kernels are built
/// with --fmad=false and the host without FMA contraction, so every step rounds identically.
/// Accuracy: within 1 ulp of glibc's exp on 4 million samples, the test allows 2
/// (tests/unit/test_portable_exp.cpp); about as fast as glibc's exp on the development VM.

#include <cmath>
#include <cstring>

#include "ompl_infeas/core/host_device.h"

namespace ompl_infeas
{
    namespace detail
    {
        /// 2^e for e in [-1022, 1023], from its bits (exact, and no library call).
        OMPL_INFEAS_HD inline double powerOfTwo(int e)
        {
            const long long bits = static_cast<long long>(e + 1023) << 52;
#if defined(__CUDA_ARCH__)
            return __longlong_as_double(bits);
#else
            double d;
            std::memcpy(&d, &bits, sizeof d);
            return d;
#endif
        }

        /// y 2^m for |m| <= 1100: one rounding at most (into the subnormals), like ldexp.
        OMPL_INFEAS_HD inline double scaleByPowerOfTwo(double y, int m)
        {
            if (m < -1000)
                return (y * powerOfTwo(m + 1000)) * powerOfTwo(-1000);
            if (m > 1000)
                return (y * powerOfTwo(m - 1000)) * powerOfTwo(1000);
            return y * powerOfTwo(m);
        }
    }  // namespace detail

    namespace detail
    {
// 2^(j/32) for j = 0..31, each correctly rounded (computed to 60 digits). One list for the host
// table and the device's constant-memory copy (device code cannot index a host array).
#define OMPL_INFEAS_EXP2_FRACTIONS                                                                       \
    {                                                                                                    \
        1.0, 1.0218971486541166, 1.0442737824274138, 1.0671404006768237, 1.0905077326652577,    \
        1.1143867425958924, 1.1387886347566916, 1.1637248587775775, 1.189207115002721, 1.215247359980469, \
        1.241857812073484, 1.2690509571917332, 1.2968395546510096, 1.3252366431597413, 1.3542555469368927, \
        1.383909881963832, 1.4142135623730951, 1.4451808069770467, 1.4768261459394993, 1.5091644275934228, \
        1.5422108254079407, 1.5759808451078865, 1.6104903319492543, 1.645755478153965, 1.681792830507429,  \
        1.718619298122478, 1.7562521603732995, 1.7947090750031072, 1.8340080864093424, 1.8741676341103,    \
        1.9152065613971474, 1.9571441241754002  \
    }
        inline constexpr double exp2FractionsHost[32] = OMPL_INFEAS_EXP2_FRACTIONS;
#if defined(__CUDACC__)
        static __constant__ double exp2FractionsDevice[32] = OMPL_INFEAS_EXP2_FRACTIONS;
#endif
#undef OMPL_INFEAS_EXP2_FRACTIONS
    }  // namespace detail

    /// \brief e^x, within 2 ulp; the same double on the CPU and the GPU for the same x.
    OMPL_INFEAS_HD inline double portableExp(double x)
    {
        if (!(x == x))
            return x;  // NaN
        if (x > 709.782712893384)
            return HUGE_VAL;
        if (x < -745.1332191019412)
            return 0.0;
        // Tang's reduction: x = (32 m + j) ln2 / 32 + r with |r| <= ln2 / 64, so that
        // e^x = 2^m 2^(j/32) e^r. ln2 / 32 is split in two (Cody and Waite) so that k * hi is
        // exact for every k in range and r keeps its low bits.
        const double thirtyTwoOverLn2 = 46.16624130844683;
        const double ln2Over32Hi = 6.93147180369123816490e-01 / 32;  // 32 significant bits
        const double ln2Over32Lo = 1.90821492927058770002e-10 / 32;  // ln2 / 32 - ln2Over32Hi
        // Round to the nearest integer by adding and subtracting 1.5 * 2^52 (exact in IEEE
        // double for |x 32 / ln2| < 2^51; neither compiler may fold it without fast-math).
        const double shifter = 6755399441055744.0;
        const double k = (x * thirtyTwoOverLn2 + shifter) - shifter;
        const double r = (x - k * ln2Over32Hi) - k * ln2Over32Lo;
        const int ki = static_cast<int>(k);
        const int j = ki & 31, m = (ki - j) / 32;
        // Taylor series to r^6 / 6!: the rest is below 3.5e-18 relative for |r| <= 0.0109.
        double p = 0.001388888888888889;
        p = 0.008333333333333333 + r * p;
        p = 0.041666666666666664 + r * p;
        p = 0.16666666666666666 + r * p;
        p = 0.5 + r * p;
        p = r + r * (r * p);  // e^r - 1, kept apart from the 1 so that its low bits survive
#if defined(__CUDA_ARCH__)
        const double t = detail::exp2FractionsDevice[j];
#else
        const double t = detail::exp2FractionsHost[j];
#endif
        return detail::scaleByPowerOfTwo(t + t * p, m);
    }
}  // namespace ompl_infeas

#endif
