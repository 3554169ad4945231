#ifndef OMPL_INFEAS_TRACING_COARSE_COVER_H
#define OMPL_INFEAS_TRACING_COARSE_COVER_H

/// \file
/// \brief Batch triangulation's closure test, shared by the CPU backend and the CUDA kernel: the
/// coarse N-simplices (base and part order) and, for a fine edge, the coarse simplices that hold
/// its fine 2-simplex cofaces but none of which has been subdivided.

#include <cstdint>

#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/coxeter/locate_exact.h"
#include "ompl_infeas/coxeter/queries.h"

namespace ompl_infeas::tracing
{
    /// \brief A coarse N-simplex: base vertex and the order of its singleton parts (N last).
    template <int N>
    struct CoarseSimplex
    {
        coxeter::Vertex<N> base;
        std::uint8_t order[N];
    };

    /// \brief Lexicographic by base, then by order.
    template <int N>
    OMPL_INFEAS_HD inline bool operator<(const CoarseSimplex<N> &a, const CoarseSimplex<N> &b)
    {
        for (int i = 0; i < N; ++i)
            if (a.base.c[i] != b.base.c[i])
                return a.base.c[i] < b.base.c[i];
        for (int i = 0; i < N; ++i)
            if (a.order[i] != b.order[i])
                return a.order[i] < b.order[i];
        return false;
    }

    template <int N>
    OMPL_INFEAS_HD inline bool operator==(const CoarseSimplex<N> &a, const CoarseSimplex<N> &b)
    {
        if (!(a.base == b.base))
            return false;
        for (int i = 0; i < N; ++i)
            if (a.order[i] != b.order[i])
                return false;
        return true;
    }

    /// \brief The coarse simplex of a canonical N-simplex (singleton parts).
    template <int N>
    OMPL_INFEAS_HD inline CoarseSimplex<N> fromSimplex(const coxeter::Simplex<N> &s)
    {
        CoarseSimplex<N> c{};
        c.base = s.base;
        for (int j = 0; j < N; ++j)
        {
            int bit = 0;
            while (((s.parts[j] >> bit) & 1u) == 0)
                ++bit;
            c.order[j] = static_cast<std::uint8_t>(bit);
        }
        return c;
    }

    /// \brief Bits per base coordinate when a coarse simplex is packed into 128 bits (3 bits per
    /// order entry): N = 6: 18, N = 7: 15, N = 8: 13.
    template <int N>
    OMPL_INFEAS_HD constexpr int coarseKeyCoordinateBits()
    {
        return (128 - 3 * N) / N < 32 ? (128 - 3 * N) / N : 32;
    }

    /// \brief Packs a coarse simplex into a 128-bit key (for the device's hash set). Returns false
    /// when a base coordinate does not fit.
    template <int N>
    OMPL_INFEAS_HD inline bool packCoarseSimplex(const CoarseSimplex<N> &c, coxeter::EdgeKey &key)
    {
        constexpr int bits = coarseKeyCoordinateBits<N>();
        constexpr std::int64_t low = -(std::int64_t{1} << (bits - 1)), high = (std::int64_t{1} << (bits - 1)) - 1;
        key.hi = 0;
        key.lo = 0;
        for (int i = 0; i < N; ++i)
            coxeter::detail::putBits(key, 3 * i, c.order[i], 3);
        for (int i = 0; i < N; ++i)
        {
            const std::int64_t v = c.base.c[i];
            if (v < low || v > high)
                return false;
            coxeter::detail::putBits(key, 3 * N + i * bits, static_cast<std::uint64_t>(v - low), bits);
        }
        return true;
    }

    /// \brief For the fine edge \e e of a triangulation k times finer than the coarse one: calls
    /// emit(CoarseSimplex) once per fine 2-simplex coface of \e e whose coarse face (the smallest
    /// coarse simplex holding it, located exactly from its barycenter) has no N-simplex coface
    /// with processed(CoarseSimplex) true, with the least such coface. Those are the coarse
    /// simplices a closure round must subdivide next.
    template <int N, class Processed, class Emit>
    OMPL_INFEAS_HD inline void forEachUncoveredCoface(const coxeter::Edge<N> &e, int k, Processed &&processed, Emit &&emit)
    {
        const std::int64_t d = 3 * static_cast<std::int64_t>(k);
        coxeter::forEachTriangleCoface<N>(e, [&](const coxeter::Simplex<N> &t) {
            std::int64_t sum[N];
            for (int j = 0; j < N; ++j)
                sum[j] = 0;
            for (int v = 0; v < 3; ++v)
            {
                const coxeter::Vertex<N> u = coxeter::vertexOf<N>(t, v);
                for (int j = 0; j < N; ++j)
                    sum[j] += u.c[j];
            }
            coxeter::Simplex<N> face{};
            coxeter::locateExact<N>(sum, d, face);
            bool covered = false, haveFirst = false;
            CoarseSimplex<N> first{};
            coxeter::forEachFullCoface<N>(face, [&](const coxeter::Simplex<N> &c) {
                if (covered)
                    return;
                const CoarseSimplex<N> candidate = fromSimplex<N>(c);
                covered = processed(candidate);
                if (!haveFirst || candidate < first)
                    first = candidate;
                haveFirst = true;
            });
            if (!covered)
                emit(first);
        });
    }
}  // namespace ompl_infeas::tracing

#endif
