#ifndef OMPL_INFEAS_TRACING_SUBDIVISION_TEMPLATE_H
#define OMPL_INFEAS_TRACING_SUBDIVISION_TEMPLATE_H

/// \file
/// \brief The local subdivision of one coarse N-simplex into the triangulation k times finer,
/// computed once per (N, k) and mapped onto every coarse simplex.
///
/// A coarse N-simplex (v, ({p_0}, ..., {p_{N-1}}, {N})) holds the points y = v + sum_j t_j e_{p_j}
/// with 1 >= t_0 >= ... >= t_{N-1} >= 0. In the fine lattice (coordinates times k) its points are
/// k v + w with w_{p_j} = l_j, and the fine lattice points inside are the integer l with
/// k >= l_0 >= l_1 >= ... >= l_{N-1} >= 0: the integer inside-test, no floating point. The
/// Freudenthal-Kuhn triangulation is invariant under integer translations and permutations of
/// the coordinates, so the fine edges inside every coarse simplex are the fine edges of the
/// canonical one (v = 0, p = identity), moved by the simplex's permutation and k v. The template
/// lists those local points and the edges (l, l + 1_m) with both ends inside.

#include <cstdint>
#include <vector>

#include "ompl_infeas/coxeter/simplex.h"

namespace ompl_infeas::tracing
{
    template <int N>
    struct SubdivisionTemplate
    {
        int k{1};
        /// Local lattice points inside the canonical simplex, C(k + N, N) of them.
        std::vector<coxeter::Vertex<N>> points;
        /// Fine edges inside it: indices of their two ends in points, and the local mask.
        struct LocalEdge
        {
            std::uint32_t from;
            std::uint32_t to;
            coxeter::PartMask mask;
        };
        std::vector<LocalEdge> edges;
    };

    /// \brief True when local point l lies in the closed canonical simplex of size k.
    template <int N>
    OMPL_INFEAS_HD inline bool insideCanonicalSimplex(const coxeter::Vertex<N> &l, int k)
    {
        if (l.c[0] > k || l.c[N - 1] < 0)
            return false;
        for (int j = 1; j < N; ++j)
            if (l.c[j] > l.c[j - 1])
                return false;
        return true;
    }

    /// \brief The fine vertex of local point l in the coarse simplex with base v and order p.
    template <int N>
    OMPL_INFEAS_HD inline coxeter::Vertex<N> toFine(const coxeter::Vertex<N> &l, const coxeter::Vertex<N> &v,
                                                    const std::uint8_t *order, int k)
    {
        coxeter::Vertex<N> y{};
        for (int j = 0; j < N; ++j)
            y.c[order[j]] = k * v.c[order[j]] + l.c[j];
        return y;
    }

    /// \brief The fine mask of a local mask under the simplex's order (bit j -> bit order[j]).
    template <int N>
    OMPL_INFEAS_HD inline coxeter::PartMask toFineMask(coxeter::PartMask local, const std::uint8_t *order)
    {
        coxeter::PartMask m = 0;
        for (int j = 0; j < N; ++j)
            if ((local >> j) & 1u)
                m = static_cast<coxeter::PartMask>(m | (1u << order[j]));
        return m;
    }

    /// \brief Builds the template for subdivision factor k >= 1. Throws std::invalid_argument
    /// for k < 1 or a template too large to index (k beyond a few hundred).
    template <int N>
    SubdivisionTemplate<N> makeSubdivisionTemplate(int k);
}  // namespace ompl_infeas::tracing

#endif
