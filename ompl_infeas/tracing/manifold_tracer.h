#ifndef OMPL_INFEAS_TRACING_MANIFOLD_TRACER_H
#define OMPL_INFEAS_TRACING_MANIFOLD_TRACER_H

#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "ompl_infeas/coxeter/coxeter_triangulation.h"
#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/manifold/implicit_function.h"

namespace ompl_infeas::tracing
{
    /// \brief An axis-aligned box of configuration space (the planner's joint limits).
    struct BoundsBox
    {
        Eigen::VectorXd lower;
        Eigen::VectorXd upper;
    };

    /// \brief What tracing did, for benchmarks and the proof's record.
    struct TracingStatistics
    {
        std::size_t seeds{0};
        /// \brief Seeds that could be located (finite, within the lattice's range).
        std::size_t seedsLocated{0};
        /// \brief BFS levels after the seed level.
        std::size_t levels{0};
        /// \brief Edges whose sign change was tested (each once).
        std::size_t edgesTested{0};
        /// \brief Lattice vertices at which M was evaluated (each once: the vertex cache).
        std::size_t functionEvaluations{0};
        /// \brief Intersecting edges left unexpanded because both ends are more than one
        /// simplex outside the bounds.
        std::size_t edgesBeyondBounds{0};
        double seconds{0.0};
    };

    /// \brief The traced piecewise-linear surface: the edges of the triangulation that cross
    /// M = 0, reachable from the seeds, each with its intersection point.
    struct TracedManifold
    {
        int dimension{0};
        /// \brief Canonical edge keys, sorted ascending (deterministic for any thread count).
        std::vector<coxeter::EdgeKey> edges;
        /// \brief Row-major, edges.size() x dimension: point k lies on edge k.
        std::vector<double> points;
        /// \brief True when some intersecting edge has an endpoint outside the bounds box.
        bool leavesBounds{false};
        /// \brief True when TracingOptions::maxEdges stopped the trace early.
        bool truncated{false};
        TracingStatistics statistics;
    };

    /// \brief Settings of manifold tracing.
    struct TracingOptions
    {
        /// \brief Worker threads; 0 uses every hardware thread. The result does not depend on it.
        unsigned threads{0};
        /// \brief Refine each intersection point along its edge until |M| <= refineTolerance
        /// (regula falsi, Illinois variant), instead of GUDHI's single linear interpolation.
        bool refinePoints{false};
        double refineTolerance{1e-10};
        int refineIterations{60};
        /// \brief Stop (and set TracedManifold::truncated) after this many intersecting edges.
        std::size_t maxEdges{50'000'000};
        /// \brief Polled between BFS levels (and batches); true stops the trace, which is then
        /// marked truncated. Lets a planner's termination condition cut a trace short.
        std::function<bool()> shouldStop;
        /// \brief Traces instead of the CPU tracer: the CUDA backend's cuda::DeviceTracer, which
        /// must return the CPU's result for the same inputs. traceManifold calls it after its
        /// input checks, with these options less this hook. It may throw; the exception reaches
        /// the caller. Batch triangulation's coarse trace and the edge budget's pilots use it too.
        std::function<TracedManifold(const coxeter::CoxeterTriangulation &, const Eigen::MatrixXd &,
                                     const BoundsBox &, const TracingOptions &)>
            traceWith;
    };

    /// \brief Traces M = 0 on the triangulation from the seed points (one row each).
    ///
    /// The N-simplex of each seed is located and its intersecting edges kept; then a
    /// level-synchronous breadth-first search: every 2-simplex coface of a frontier edge gives
    /// two more edges, those not tested before are tested, and the intersecting ones form the
    /// next frontier. An edge (u, w) intersects when M(u) and M(w) have opposite signs or one is
    /// exactly zero (GUDHI's convention; both zero counts too). M is evaluated once per vertex.
    /// Its point is the linear interpolation u + t (w - u), t = M(u) / (M(u) - M(w)).
    /// Throws std::invalid_argument when dimensions disagree or the bounds are malformed, and
    /// std::out_of_range when a vertex leaves the range of edge keys (edge_key.h).
    TracedManifold traceManifold(const manifold::ImplicitFunction &function,
                                 const coxeter::CoxeterTriangulation &triangulation, const Eigen::MatrixXd &seeds,
                                 const BoundsBox &bounds, const TracingOptions &options = {});
}  // namespace ompl_infeas::tracing

#endif
