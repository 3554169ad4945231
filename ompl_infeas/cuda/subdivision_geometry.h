#ifndef OMPL_INFEAS_CUDA_SUBDIVISION_GEOMETRY_H
#define OMPL_INFEAS_CUDA_SUBDIVISION_GEOMETRY_H

#include "ompl_infeas/coxeter/coxeter_triangulation.h"
#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/cuda/subdivider.h"
#include "ompl_infeas/tracing/manifold_tracer.h"

namespace ompl_infeas::cuda
{
    /// \brief The geometry of batch triangulation on \e fine with subdivision factor \e k inside
    /// \e bounds, for DeviceSubdivider.
    inline SubdivisionGeometry subdivisionGeometry(const coxeter::CoxeterTriangulation &fine, int k,
                                                   const tracing::BoundsBox &bounds)
    {
        SubdivisionGeometry g;
        const int n = fine.dimension();
        g.dimension = n;
        g.k = k;
        // The same map (inverse included) the CPU's batch triangulation uses.
        coxeter::dispatchDimension(n, [&](auto d) {
            constexpr int N = decltype(d)::value;
            const coxeter::LatticeMap<N> map = fine.latticeMap<N>();
            g.matrix.assign(map.matrix, map.matrix + N * N);
            g.inverse.assign(map.inverse, map.inverse + N * N);
            g.offset.assign(map.offset, map.offset + N);
        });
        for (int i = 0; i < n; ++i)
        {
            g.lower.push_back(bounds.lower(i));
            g.upper.push_back(bounds.upper(i));
        }
        return g;
    }
}  // namespace ompl_infeas::cuda

#endif
