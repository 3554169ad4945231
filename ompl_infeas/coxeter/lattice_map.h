#ifndef OMPL_INFEAS_COXETER_LATTICE_MAP_H
#define OMPL_INFEAS_COXETER_LATTICE_MAP_H

/// \file
/// \brief The affine map between lattice coordinates and configuration space, x = M y + offset,
/// with the two point queries that use it: the Cartesian coordinates of a vertex and the
/// simplex that contains a point. Plain data and inline functions, shared host/device.

#include <cmath>

#include "ompl_infeas/coxeter/simplex.h"

namespace ompl_infeas::coxeter
{
    /// \brief Row-major M (scale included), its inverse, and the offset.
    template <int N>
    struct LatticeMap
    {
        double matrix[N * N];
        double inverse[N * N];
        double offset[N];
    };

    /// \brief x = M v + offset, for a lattice vertex v.
    template <int N>
    OMPL_INFEAS_HD inline void cartesian(const LatticeMap<N> &map, const Vertex<N> &v, double *x)
    {
        for (int i = 0; i < N; ++i)
        {
            double acc = 0.0;
            for (int j = 0; j < N; ++j)
                acc += map.matrix[i * N + j] * static_cast<double>(v.c[j]);
            x[i] = acc + map.offset[i];
        }
    }

    /// \brief Per axis i, the largest |x_i| extent of a lattice edge (v, v + 1_mask): how far one
    /// simplex reaches along that axis (the tracers' margin around the bounds).
    template <int N>
    OMPL_INFEAS_HD inline void simplexExtent(const LatticeMap<N> &map, double *extent)
    {
        for (int i = 0; i < N; ++i)
        {
            extent[i] = 0.0;
            for (unsigned mask = 1; mask < (1u << N); ++mask)
            {
                double sum = 0.0;
                for (int j = 0; j < N; ++j)
                    if ((mask >> j) & 1u)
                        sum += map.matrix[i * N + j];
                extent[i] = fabs(sum) > extent[i] ? fabs(sum) : extent[i];
            }
        }
    }

    /// \brief Fractional parts closer than this are treated as equal when locating, which puts the
    /// point on a face: the smallest simplex that holds it is returned (GUDHI's rule).
    constexpr double kLocateTolerance = 1e-9;

    /// \brief Lattice coordinates beyond this magnitude cannot be located (int32 vertices).
    constexpr double kLocateLimit = 1073741824.0;  // 2^30

    /// \brief The smallest simplex containing point \e p, in canonical form. Returns false, and
    /// leaves \e out unspecified, when the point is not finite or lies beyond kLocateLimit.
    ///
    /// y = M^-1 (p - offset); the base is floor(y); the indices 0..N are ordered by decreasing
    /// fractional part (z_N = 0) and a new part starts only where z drops by more than
    /// kLocateTolerance.
    template <int N>
    OMPL_INFEAS_HD inline bool locate(const LatticeMap<N> &map, const double *p, Simplex<N> &out)
    {
        double z[N + 1];
        for (int i = 0; i < N; ++i)
        {
            double y = 0.0;
            for (int j = 0; j < N; ++j)
                y += map.inverse[i * N + j] * (p[j] - map.offset[j]);
            if (!(y > -kLocateLimit && y < kLocateLimit))  // also rejects NaN
                return false;
            const double f = floor(y);
            out.base.c[i] = static_cast<std::int32_t>(f);
            z[i] = y - f;
        }
        z[N] = 0.0;
        partitionByFraction<N, double>(z, kLocateTolerance, out);
        // z_N = 0 is the smallest fractional part, so N's part is already last: canonical.
        return true;
    }
}  // namespace ompl_infeas::coxeter

#endif
