#ifndef OMPL_INFEAS_PROOF_SURFACE_FACETS_H
#define OMPL_INFEAS_PROOF_SURFACE_FACETS_H

/// \file
/// \brief The facets of a proof's piecewise-linear surface, each once: the fine N-simplices its
/// traced edges pass through, with M's values at their vertices. Shared by facet certification
/// and by the Monte Carlo check of a surface (benchmarks/surface_sample.cpp).

#include <algorithm>
#include <cstddef>
#include <vector>

#include "ompl_infeas/coxeter/edge_key_check.h"
#include "ompl_infeas/coxeter/lattice_map.h"
#include "ompl_infeas/coxeter/queries.h"
#include "ompl_infeas/proof/infeasibility_proof.h"
#include "ompl_infeas/proof/simplex_values.h"
#include "ompl_infeas/proof/vertex_values.h"
#include "ompl_infeas/tracing/crossing.h"

namespace ompl_infeas::proof
{
    /// \brief Walks the facets of a proof's surface that its traced edges own. Each fine
    /// N-simplex with a traced edge is owned by its smallest traced crossing edge (closure makes
    /// every crossing edge of it traced within the cube), so walking the owned simplices of every
    /// edge visits each facet once, and disjoint ranges of edges can be walked by different
    /// threads with nothing shared but the proof. One per thread: it caches M at the vertices it
    /// has seen (sorted keys keep a range's cofaces close).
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
                // Vertices u_j = u_{j-1} + e(P_{j-1}); the edge from u_a to u_b has base u_a and
                // mask P_a u ... u P_{b-1} (coxeter::forEachEdge's rule, here with the end values
                // at hand).
                SimplexValues<N> simplex{};
                coxeter::Vertex<N> u[N + 1];
                coxeter::fullSimplexVertices<N>(s, u);
                for (int j = 0; j <= N; ++j)
                    simplex.f[j] = valueAt_(u[j]);
                crossingKeys_.clear();
                for (int va = 0; va < N; ++va)
                {
                    coxeter::PartMask mask = 0;
                    for (int vb = va + 1; vb <= N; ++vb)
                    {
                        mask = static_cast<coxeter::PartMask>(mask | s.parts[vb - 1]);
                        if (tracing::crosses(simplex.f[va], simplex.f[vb]))
                            crossingKeys_.push_back(coxeter::packEdgeKeyOrThrow<N>(coxeter::Edge<N>{u[va], mask}));
                    }
                }
                std::sort(crossingKeys_.begin(), crossingKeys_.end());
                for (const coxeter::EdgeKey &k : crossingKeys_)
                {
                    if (k == key)
                        break;  // this edge owns the simplex
                    if (std::binary_search(proof_.edges.begin(), proof_.edges.end(), k))
                        return;  // a smaller traced edge owns it
                }
                for (int j = 0; j <= N; ++j)
                    coxeter::cartesian<N>(map_, u[j], simplex.x[j]);
                visit(simplex);
            });
        }

    private:
        const InfeasibilityProof &proof_;
        const coxeter::LatticeMap<N> &map_;
        detail::VertexValues<N> valueAt_;
        std::vector<coxeter::EdgeKey> crossingKeys_;
    };
}  // namespace ompl_infeas::proof

#endif
