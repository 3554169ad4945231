#ifndef OMPL_INFEAS_PROOF_EDGE_VERTEX_VALUES_H
#define OMPL_INFEAS_PROOF_EDGE_VERTEX_VALUES_H

/// \file
/// \brief M at the vertices of one edge's full cofaces, each evaluated once, for the device's
/// examination of an edge (OMPL_INFEAS_HD, no heap). An edge of part sizes p and N + 1 - p has
/// p! (N + 1 - p)! cofaces but only 2^p + 2^(N + 1 - p) - 2 distinct vertices among them (720
/// cofaces and 64 vertices for N = 6, p = 1), so evaluating M once per vertex instead of once
/// per coface vertex saves most of an edge's RBF evaluations.

#include <cstdint>

#include "ompl_infeas/coxeter/simplex.h"
#include "ompl_infeas/core/host_device.h"

namespace ompl_infeas::proof
{
    /// \brief M's values at the vertices of edge \e base's cofaces, indexed by the vertex's
    /// offset from the edge's base: every such vertex is base + 1_S for a set S of coordinates
    /// (offsets in {0, 1}^N) or base - 1_S (offsets in {-1, 0}^N, where the part holds the
    /// element N, whose step is -(1, ..., 1)). Slot S for the first kind, 2^N + S for the second;
    /// a vertex of any other offset is not cached.
    template <int N>
    class EdgeVertexValues
    {
    public:
        static constexpr int kSlots = 2 << N;

        OMPL_INFEAS_HD explicit EdgeVertexValues(const coxeter::Vertex<N> &base) : base_(base)
        {
            for (int w = 0; w < kWords; ++w)
                known_[w] = 0;
        }

        /// \brief The slot of vertex \e u, or -1 where its offset from the base is of neither kind.
        OMPL_INFEAS_HD int slot(const coxeter::Vertex<N> &u) const
        {
            int up = 0, down = 0;
            for (int i = 0; i < N; ++i)
            {
                const std::int64_t d = static_cast<std::int64_t>(u.c[i]) - base_.c[i];
                if (d == 1)
                    up |= 1 << i;
                else if (d == -1)
                    down |= 1 << i;
                else if (d != 0)
                    return -1;
            }
            if (up != 0 && down != 0)
                return -1;
            return down != 0 ? (1 << N) + down : up;
        }

        /// \brief M at \e u (Cartesian point \e x), from the cache or evaluate(x), then cached.
        template <class Evaluate>
        OMPL_INFEAS_HD double operator()(const coxeter::Vertex<N> &u, const double *x, Evaluate &&evaluate)
        {
            const int s = slot(u);
            if (s < 0)
                return evaluate(x);
            const std::uint64_t bit = std::uint64_t{1} << (s % 64);
            if ((known_[s / 64] & bit) == 0)
            {
                values_[s] = evaluate(x);
                known_[s / 64] |= bit;
            }
            return values_[s];
        }

    private:
        static constexpr int kWords = (kSlots + 63) / 64;
        coxeter::Vertex<N> base_;
        std::uint64_t known_[kWords];
        double values_[kSlots];
    };
}  // namespace ompl_infeas::proof

#endif
