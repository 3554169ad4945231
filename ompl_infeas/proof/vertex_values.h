#ifndef OMPL_INFEAS_PROOF_VERTEX_VALUES_H
#define OMPL_INFEAS_PROOF_VERTEX_VALUES_H

/// \file
/// \brief M at lattice vertices, each evaluated once: what the proof checks re-read most.

#include "ompl_infeas/coxeter/edge_key_check.h"
#include "ompl_infeas/coxeter/lattice_map.h"
#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/tracing/key_table.h"

namespace ompl_infeas::proof::detail
{
    /// \brief The function's value at lattice vertices, cached; one per thread (not thread-safe).
    template <int N>
    class VertexValues
    {
    public:
        VertexValues(const manifold::ImplicitFunction &function, const coxeter::LatticeMap<N> &map)
          : function_(function), map_(map)
        {
        }

        double operator()(const coxeter::Vertex<N> &u)
        {
            const coxeter::EdgeKey key = coxeter::packEdgeKeyOrThrow<N>(coxeter::Edge<N>{u, 0});
            if (const double *hit = cache_.find(key))
                return *hit;
            double x[N], value = 0.0;
            coxeter::cartesian<N>(map_, u, x);
            function_.values(x, 1, &value);
            cache_.insert(key, value);
            return value;
        }

    private:
        const manifold::ImplicitFunction &function_;
        const coxeter::LatticeMap<N> &map_;
        tracing::KeyTable<double> cache_;
    };
}  // namespace ompl_infeas::proof::detail

#endif
