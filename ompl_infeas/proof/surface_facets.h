#ifndef OMPL_INFEAS_PROOF_SURFACE_FACETS_H
#define OMPL_INFEAS_PROOF_SURFACE_FACETS_H

/// \file
/// \brief The facets of a proof's piecewise-linear surface, each once: the fine N-simplices its
/// traced edges pass through, with M's values at their vertices. Shared by facet certification
/// and by the Monte Carlo check of a surface (benchmarks/surface_sample.cpp).

#include <cstddef>

#include "ompl_infeas/coxeter/edge_key_check.h"
#include "ompl_infeas/coxeter/lattice_map.h"
#include "ompl_infeas/coxeter/queries.h"
#include "ompl_infeas/proof/facet_ownership.h"
#include "ompl_infeas/proof/infeasibility_proof.h"
#include "ompl_infeas/proof/simplex_values.h"
#include "ompl_infeas/proof/vertex_values.h"

namespace ompl_infeas::proof
{
    /// \brief Walks the facets of a proof's surface that its traced edges own (proof::facetOwnership:
    /// each facet once), so disjoint ranges of edges can be walked by different threads with
    /// nothing shared but the proof. One per thread: it caches M at the vertices it has seen
    /// (sorted keys keep a range's cofaces close).
    template <int N>
    class SurfaceFacets
    {
    public:
        SurfaceFacets(const InfeasibilityProof &proof, const manifold::ImplicitFunction &function,
                      const coxeter::LatticeMap<N> &map)
          : proof_(proof), map_(map), valueAt_(function, map)
        {
        }

        /// \brief Calls visit(simplex) for each fine simplex owned by traced edge e.
        template <class Visit>
        void forEachOwned(std::size_t e, Visit &&visit)
        {
            const coxeter::EdgeKey key = proof_.edges[e];
            const coxeter::Edge<N> edge = coxeter::unpackEdgeKey<N>(key);
            coxeter::forEachFullCoface<N>(edge, [&](const coxeter::Simplex<N> &s) {
                SimplexValues<N> simplex{};
                coxeter::Vertex<N> u[N + 1];
                coxeter::fullSimplexVertices<N>(s, u);
                for (int j = 0; j <= N; ++j)
                    simplex.f[j] = valueAt_(u[j]);
                const OwnershipAnswer<N> owner =
                    facetOwnership<N>(s, u, simplex.f, key, proof_.edges.data(), proof_.edges.size());
                if (owner.ownership == Ownership::Unkeyable)
                    coxeter::packEdgeKeyOrThrow<N>(owner.unkeyable);  // throws, naming the coordinate
                if (owner.ownership != Ownership::Owned)
                    return;
                for (int j = 0; j <= N; ++j)
                    coxeter::cartesian<N>(map_, u[j], simplex.x[j]);
                visit(simplex);
            });
        }

    private:
        const InfeasibilityProof &proof_;
        const coxeter::LatticeMap<N> &map_;
        detail::VertexValues<N> valueAt_;
    };
}  // namespace ompl_infeas::proof

#endif
