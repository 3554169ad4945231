#ifndef OMPL_INFEAS_PROOF_FACET_OWNERSHIP_H
#define OMPL_INFEAS_PROOF_FACET_OWNERSHIP_H

/// \file
/// \brief Which traced edge owns a fine N-simplex of the surface: the rule that makes every facet
/// counted once, written once for the CPU's walk (proof::SurfaceFacets) and the device's edge
/// examination (proof::precheckEdge). OMPL_INFEAS_HD, no heap.

#include <cstddef>

#include "ompl_infeas/core/host_device.h"
#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/coxeter/simplex.h"
#include "ompl_infeas/tracing/crossing.h"

namespace ompl_infeas::proof
{
    /// \brief Whether an edge owns a simplex, or that the simplex has a crossing edge whose key
    /// cannot be packed (then nobody can say: the CPU throws, the device hands the edge back).
    enum class Ownership : unsigned char
    {
        Owned,
        NotOwned,
        Unkeyable
    };

    /// \brief The answer of facetOwnership, with the edge that could not be keyed where that was
    /// the answer (so that the CPU can name it in its error).
    template <int N>
    struct OwnershipAnswer
    {
        Ownership ownership{Ownership::Owned};
        coxeter::Edge<N> unkeyable{};
    };

    namespace detail
    {
        /// Is \e key among the sorted \e edges? (std::binary_search, for the device.)
        OMPL_INFEAS_HD inline bool tracedEdge(const coxeter::EdgeKey *edges, std::size_t count,
                                              const coxeter::EdgeKey &key)
        {
            std::size_t lo = 0, hi = count;
            while (lo < hi)
            {
                const std::size_t mid = lo + (hi - lo) / 2;
                if (edges[mid] < key)
                    lo = mid + 1;
                else
                    hi = mid;
            }
            return lo < count && !(key < edges[lo]);
        }
    }  // namespace detail

    /// \brief Does traced edge \e key own full simplex \e s, with vertices \e u and M's values
    /// \e f there? A simplex is owned by the smallest of its crossing edges that is among the
    /// sorted traced \e edges. Closure makes every crossing edge of a traced simplex traced
    /// within the cube, so walking each traced edge's owned cofaces visits each facet once.
    template <int N>
    OMPL_INFEAS_HD inline OwnershipAnswer<N> facetOwnership(const coxeter::Simplex<N> &s,
                                                            const coxeter::Vertex<N> (&u)[N + 1],
                                                            const double (&f)[N + 1], const coxeter::EdgeKey &key,
                                                            const coxeter::EdgeKey *edges, std::size_t edgeCount)
    {
        OwnershipAnswer<N> answer{};
        // The crossing edges' keys, kept sorted as they come: at most one per pair of vertices.
        constexpr int kMaxCrossings = N * (N + 1) / 2;
        coxeter::EdgeKey crossing[kMaxCrossings];
        int crossings = 0;
        // Vertices u_j = u_{j-1} + e(P_{j-1}); the edge from u_a to u_b has base u_a and mask
        // P_a u ... u P_{b-1} (coxeter::forEachEdge's rule, here with the end values at hand).
        for (int va = 0; va < N; ++va)
        {
            coxeter::PartMask mask = 0;
            for (int vb = va + 1; vb <= N; ++vb)
            {
                mask = static_cast<coxeter::PartMask>(mask | s.parts[vb - 1]);
                if (!tracing::crosses(f[va], f[vb]))
                    continue;
                const coxeter::Edge<N> edge{u[va], mask};
                coxeter::EdgeKey k;
                if (!coxeter::packEdgeKey<N>(edge, k))
                {
                    answer.ownership = Ownership::Unkeyable;
                    answer.unkeyable = edge;
                    return answer;
                }
                int at = crossings++;
                while (at > 0 && k < crossing[at - 1])
                {
                    crossing[at] = crossing[at - 1];
                    --at;
                }
                crossing[at] = k;
            }
        }
        for (int c = 0; c < crossings; ++c)
        {
            if (crossing[c] == key)
                break;
            if (detail::tracedEdge(edges, edgeCount, crossing[c]))
            {
                answer.ownership = Ownership::NotOwned;
                return answer;
            }
        }
        return answer;
    }
}  // namespace ompl_infeas::proof

#endif
