#include "ompl_infeas/proof/intersection_points.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ompl_infeas/core/parallel_for.h"
#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/coxeter/lattice_map.h"
#include "ompl_infeas/coxeter/queries.h"
#include "ompl_infeas/proof/vertex_values.h"
#include "ompl_infeas/tracing/crossing.h"

namespace ompl_infeas::proof
{
    namespace
    {
        template <int N>
        void computePoints(const InfeasibilityProof &p, unsigned threads, std::vector<double> &points)
        {
            const manifold::RbfFunction f = p.function();
            const coxeter::LatticeMap<N> map = p.triangulation().latticeMap<N>();
            parallelFor(
                p.edges.size(), resolveThreadCount(threads),
                [&](std::size_t begin, std::size_t end, std::size_t) {
                    // Each vertex is shared by several edges: a slice evaluates it once.
                    detail::VertexValues<N> valueAt(f, map);
                    for (std::size_t e = begin; e < end; ++e)
                    {
                        double *point = points.data() + e * N;
                        const coxeter::Edge<N> edge = coxeter::unpackEdgeKey<N>(p.edges[e]);
                        if (!coxeter::edgeClearOfKeyLimits<N>(edge))
                        {
                            for (int i = 0; i < N; ++i)
                                point[i] = std::numeric_limits<double>::quiet_NaN();
                            continue;
                        }
                        const coxeter::Vertex<N> w = coxeter::edgeEnd<N>(edge);
                        double x0[N], x1[N];
                        coxeter::cartesian<N>(map, edge.base, x0);
                        coxeter::cartesian<N>(map, w, x1);
                        tracing::crossingPoint<N>(x0, x1, valueAt(edge.base), valueAt(w), point);
                    }
                },
                4096);
        }
    }  // namespace

    std::vector<double> intersectionPoints(const InfeasibilityProof &proof, unsigned threads)
    {
        std::vector<double> points(proof.edges.size() * static_cast<std::size_t>(proof.dimension));
        coxeter::dispatchDimension(proof.dimension,
                                   [&](auto n) { computePoints<decltype(n)::value>(proof, threads, points); });
        return points;
    }

    PointsAgreement comparePoints(const InfeasibilityProof &proof, const std::vector<double> &computed)
    {
        if (computed.size() != proof.points.size())
            throw std::invalid_argument("comparePoints: " + std::to_string(computed.size()) + " coordinates computed for " +
                                        std::to_string(proof.points.size()) + " stored");
        PointsAgreement agreement;
        const std::size_t n = static_cast<std::size_t>(std::max(proof.dimension, 1));
        for (std::size_t e = 0; e * n < computed.size(); ++e)
        {
            bool identical = true;
            double off = 0.0;
            for (std::size_t i = e * n; i < (e + 1) * n && i < computed.size(); ++i)
            {
                const double a = proof.points[i], b = computed[i];
                if (a == b || (std::isnan(a) && std::isnan(b)))
                    continue;
                identical = false;
                // NaN against a number is as far off as a point can be.
                off = std::isnan(a) || std::isnan(b) ? std::numeric_limits<double>::infinity()
                                                     : std::max(off, std::abs(a - b));
            }
            agreement.identical += identical ? 1 : 0;
            agreement.beyondTolerance += off > kPointTolerance ? 1 : 0;
            agreement.largest = std::max(agreement.largest, off);
        }
        return agreement;
    }
}  // namespace ompl_infeas::proof
