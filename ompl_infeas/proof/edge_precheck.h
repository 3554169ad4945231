#ifndef OMPL_INFEAS_PROOF_EDGE_PRECHECK_H
#define OMPL_INFEAS_PROOF_EDGE_PRECHECK_H

/// \file
/// \brief Batch examination of all the facets one traced edge owns, enumeration included, for
/// the device (OMPL_INFEAS_HD, no heap): the same facets as proof::SurfaceFacets::forEachOwned
/// (M's values by manifold::evaluate, as the CPU's VertexValues has them, each vertex's once per
/// edge: proof::EdgeVertexValues), each examined by precheckSimplex. An edge is certified only
/// when every facet it owns is.

#include <cstddef>

#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/coxeter/lattice_map.h"
#include "ompl_infeas/coxeter/queries.h"
#include "ompl_infeas/manifold/function_views.h"
#include "ompl_infeas/proof/edge_vertex_values.h"
#include "ompl_infeas/proof/facet_ownership.h"
#include "ompl_infeas/proof/piece_certifier.h"

namespace ompl_infeas::proof
{
    /// \brief What an edge examination found: whether every facet the edge owns was certified
    /// and, if so, how many and the walks' counts. An edge not certified is walked again on the
    /// CPU, facet by facet.
    struct EdgePrecheck
    {
        unsigned long long facets{0}, pieces{0}, outside{0};
        int deepest{0};
        unsigned char certified{0};
    };

    /// \brief Examines the facets traced edge \e e of the sorted \e edges owns (proof::facetOwnership,
    /// the rule SurfaceFacets walks by). A crossing edge whose key cannot be packed leaves the
    /// edge uncertified: the CPU decides it.
    template <int N>
    OMPL_INFEAS_HD inline EdgePrecheck precheckEdge(const PieceGeometry<N> &g, const PieceSettings &o,
                                                    const coxeter::LatticeMap<N> &map, const manifold::RbfView &f,
                                                    const coxeter::EdgeKey *edges, std::size_t edgeCount,
                                                    std::size_t e)
    {
        EdgePrecheck out{};
        out.certified = 1;
        const coxeter::EdgeKey key = edges[e];
        const coxeter::Edge<N> edge = coxeter::unpackEdgeKey<N>(key);
        EdgeVertexValues<N> valueAt(edge.base);
        const auto evaluateAt = [&f](const double *x) { return manifold::evaluate(f, x); };
        coxeter::forEachFullCoface<N>(edge, [&](const coxeter::Simplex<N> &s) {
            if (out.certified == 0)
                return;  // the CPU walks this edge again anyway
            SimplexValues<N> simplex{};
            coxeter::Vertex<N> u[N + 1];
            coxeter::fullSimplexVertices<N>(s, u);
            for (int j = 0; j <= N; ++j)
            {
                // The CPU keys every vertex for its cache of values, and throws where one cannot
                // be keyed: such an edge is the CPU's to decide.
                coxeter::EdgeKey vertexKey;
                if (!coxeter::packEdgeKey<N>(coxeter::Edge<N>{u[j], 0}, vertexKey))
                {
                    out.certified = 0;
                    return;
                }
                coxeter::cartesian<N>(map, u[j], simplex.x[j]);
                simplex.f[j] = valueAt(u[j], simplex.x[j], evaluateAt);
            }
            const OwnershipAnswer<N> owner = facetOwnership<N>(s, u, simplex.f, key, edges, edgeCount);
            if (owner.ownership == Ownership::Unkeyable)
            {
                out.certified = 0;
                return;
            }
            if (owner.ownership == Ownership::NotOwned)
                return;
            ++out.facets;
            const FacetPrecheck p = precheckSimplex<N>(g, o, simplex);
            if (p.certified == 0)
            {
                out.certified = 0;
                return;
            }
            out.pieces += p.pieces;
            out.outside += p.outside;
            out.deepest = p.deepest > out.deepest ? p.deepest : out.deepest;
        });
        return out;
    }
}  // namespace ompl_infeas::proof

#endif
