#ifndef OMPL_INFEAS_PROOF_SIMPLEX_VALUES_H
#define OMPL_INFEAS_PROOF_SIMPLEX_VALUES_H

/// \file
/// \brief A fine simplex with M's values at its vertices, and the surface's points inside it:
/// shared by the CPU's facet walk, facet certification and its CUDA kernel.

#include "ompl_infeas/core/host_device.h"
#include "ompl_infeas/tracing/crossing.h"

namespace ompl_infeas::proof
{
    /// \brief A simplex in the unit cube with M's linear interpolant given at its vertices.
    template <int N>
    struct SimplexValues
    {
        double x[N + 1][N];
        double f[N + 1];
    };

    namespace detail
    {
        /// The most points surfacePoints writes: z zero vertices and k positive and m negative
        /// ones (z + k + m = N + 1) give z + k m, largest at z = 0 with k and m balanced, or at
        /// z = N + 1 (every vertex zero) when that is more (N = 2).
        template <int N>
        constexpr int mostSurfacePoints()
        {
            int most = 0;
            for (int z = 0; z <= N + 1; ++z)
            {
                const int rest = N + 1 - z, k = rest / 2;
                const int points = z + k * (rest - k);
                most = points > most ? points : most;
            }
            return most;
        }
    }  // namespace detail

    /// \brief The largest number of points surfacePoints can write for an N-simplex (12 for
    /// N = 6): the size of every per-point array of the facet examination, which the device
    /// keeps in each thread's local memory.
    template <int N>
    constexpr int kMaxSurfacePoints = detail::mostSurfacePoints<N>();

    /// \brief The points whose convex hull is the zero set of the interpolant inside the simplex:
    /// the vertices where it is zero and the crossing points of the edges along which its sign
    /// changes (in tracing::crossingPoint's arithmetic, as the tracer has them). Returns how many.
    template <int N>
    OMPL_INFEAS_HD inline int surfacePoints(const SimplexValues<N> &p, double (*out)[N])
    {
        int count = 0;
        for (int a = 0; a <= N; ++a)
        {
            if (p.f[a] == 0.0)
            {
                for (int i = 0; i < N; ++i)
                    out[count][i] = p.x[a][i];
                ++count;
            }
            for (int b = a + 1; b <= N; ++b)
                if ((p.f[a] < 0.0 && p.f[b] > 0.0) || (p.f[a] > 0.0 && p.f[b] < 0.0))
                    tracing::crossingPoint<N>(p.x[a], p.x[b], p.f[a], p.f[b], out[count++]);
        }
        return count;
    }
}  // namespace ompl_infeas::proof

#endif
