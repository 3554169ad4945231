#ifndef OMPL_INFEAS_TRACING_FINE_CROSSING_H
#define OMPL_INFEAS_TRACING_FINE_CROSSING_H

/// \file
/// \brief One template edge of one coarse simplex in batch triangulation: the test, the edge
/// key, the crossing point and the bounds flags, shared by the CPU backend and the CUDA
/// subdivision kernel so that both find the same crossings with the same points.

#include <cstdint>

#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/coxeter/lattice_map.h"
#include "ompl_infeas/tracing/bounds_test.h"
#include "ompl_infeas/tracing/crossing.h"
#include "ompl_infeas/tracing/subdivision_template.h"

namespace ompl_infeas::tracing
{
    /// \brief A fine edge crossing M = 0.
    template <int N>
    struct FineCrossing
    {
        coxeter::EdgeKey key;
        double point[N];
        bool outsideBox;    // an endpoint outside the bounds
        bool beyondMargin;  // both endpoints more than one coarse simplex outside
    };

    /// \brief The lattice map k times coarser (tracing's margin is one coarse simplex).
    template <int N>
    OMPL_INFEAS_HD inline coxeter::LatticeMap<N> coarsenMap(coxeter::LatticeMap<N> fine, int k)
    {
        for (double &m : fine.matrix)
            m *= k;
        for (double &m : fine.inverse)
            m /= k;
        return fine;
    }

    /// \brief Fills \e x for the fine edge from \e from along the fine mask \e mask, with values
    /// f0 and f1 at its ends, which cross (crosses(f0, f1)). Returns false when the edge's base
    /// does not fit an edge key (the caller reports it).
    template <int N>
    OMPL_INFEAS_HD inline bool fineCrossing(const coxeter::LatticeMap<N> &map, const BoundsTest<N> &bounds,
                                            const coxeter::Vertex<N> &from, const coxeter::Vertex<N> &to,
                                            coxeter::PartMask mask, double f0, double f1, FineCrossing<N> &x)
    {
        double x0[N], x1[N];
        coxeter::cartesian<N>(map, from, x0);
        coxeter::cartesian<N>(map, to, x1);
        crossingPoint<N>(x0, x1, f0, f1, x.point);
        x.outsideBox = bounds.reachesOutside(x0, x1);
        x.beyondMargin = bounds.beyondMargin(x0, x1);
        return coxeter::packEdgeKey<N>(coxeter::Edge<N>{from, mask}, x.key);
    }
}  // namespace ompl_infeas::tracing

#endif
