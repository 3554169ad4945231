#ifndef OMPL_INFEAS_TRACING_BATCH_TRIANGULATION_H
#define OMPL_INFEAS_TRACING_BATCH_TRIANGULATION_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "ompl_infeas/tracing/fine_crossing_batch.h"

#include "ompl_infeas/tracing/manifold_tracer.h"

namespace ompl_infeas::tracing
{
    /// \brief The fine stage of one batch on another worker (BatchOptions::subdivideBatch).
    using SubdivideBatchFunction = std::function<void(const std::int32_t *bases, const std::uint8_t *orders,
                                                      std::size_t count, FineCrossingBatch &out)>;
    /// \brief The closure test of a round on another worker (BatchOptions::uncoveredBatch).
    using UncoveredBatchFunction = std::function<void(
        const coxeter::EdgeKey *edges, std::size_t count, const std::int32_t *processedBases,
        const std::uint8_t *processedOrders, std::size_t processedCount, std::vector<std::int32_t> &bases,
        std::vector<std::uint8_t> &orders)>;

    /// \brief Settings of batch triangulation.
    struct BatchOptions
    {
        /// \brief Subdivision factor: trace at lambda * k, subdivide each coarse simplex k times.
        int k{4};
        /// \brief Coarse N-simplices per batch; the result does not depend on it (memory does).
        std::size_t batchSize{4096};
        /// \brief Worker threads (0 = all); the result does not depend on it.
        unsigned threads{0};
        /// \brief Close the fine surface: where a fine 2-simplex at a found fine edge lies in a
        /// coarse simplex not yet subdivided (the surface crosses it without any coarse edge
        /// changing sign), subdivide that simplex too, and repeat until none is left (except
        /// more than one coarse simplex outside the bounds). Then every found fine edge has all
        /// its fine 2-simplex cofaces inside subdivided coarse simplices.
        bool closeSurface{true};
        /// \brief Called after each batch with the fine crossing points it added (row-major,
        /// \e count rows of the function's dimension). Returning true ends the triangulation
        /// early (BatchTriangulation::stoppedEarly): a caller that checks points as they come
        /// stops as soon as it has seen enough free points, since such a surface proves nothing.
        /// \e collides is null, or (with a subdivideBatch that checks points on the device)
        /// holds one verdict per point (FineCrossingBatch::collides).
        std::function<bool(const double *points, std::size_t count, const std::uint8_t *collides)> afterBatch;
        /// \brief Evaluates the function at \e count points (row-major) into \e values in one
        /// call, instead of the function's own values() on the worker threads: the CUDA
        /// backend's evaluator, which must return the same values. It may throw; the
        /// triangulation then ends and the exception reaches the caller.
        std::function<void(const double *points, std::size_t count, double *values)> evaluateValues;
        /// \brief Subdivides \e count coarse simplices (base coordinates and part order, N each,
        /// row-major) in one call, instead of the CPU's vertex values and template edges: the
        /// CUDA backend's subdivider (cuda/subdivider.h), which must find the CPU's crossings in
        /// the CPU's order. It may throw; the triangulation then ends and the exception reaches
        /// the caller. Takes precedence over evaluateValues.
        SubdivideBatchFunction subdivideBatch;
        /// \brief The closure test of a round (the least coarse simplex of each fine 2-simplex
        /// coface of \e edges whose coarse face has no coface among the \e processed simplices,
        /// tracing/coarse_cover.h), instead of the CPU's: the CUDA backend's
        /// cuda::DeviceSubdivider::uncovered, which must find the same simplices (repeats and
        /// order do not matter). Bases and orders are N values each, row-major. It may throw; the
        /// triangulation then ends and the exception reaches the caller.
        UncoveredBatchFunction uncoveredBatch;
    };

    /// \brief Counts of what batch triangulation did.
    struct BatchStatistics
    {
        std::size_t coarseEdges{0};
        /// \brief Distinct N-simplex cofaces of the coarse intersecting edges.
        std::size_t coarseSimplices{0};
        std::size_t batches{0};
        /// \brief Fine edges of the template per coarse simplex, and tested in all.
        std::size_t templateEdges{0};
        std::size_t fineEdgesTested{0};
        /// \brief Closure rounds run, and the coarse simplices they added.
        std::size_t closureRounds{0};
        std::size_t closureSimplices{0};
        double seconds{0.0};
    };

    /// \brief The fine surface, and the coarse trace it was refined from.
    struct BatchTriangulation
    {
        /// \brief Intersecting fine edges (keys of the fine triangulation), sorted, with points.
        TracedManifold fine;
        /// \brief The coarse trace at scale lambda * k.
        TracedManifold coarse;
        BatchStatistics statistics;
        /// \brief True when BatchOptions::afterBatch ended the run (fine.truncated is set too).
        bool stoppedEarly{false};
    };

    /// \brief Traces M = 0 on \e fineTriangulation.coarsened(k), takes the N-simplex cofaces of
    /// the intersecting coarse edges, deduplicates them, and subdivides them, batch by batch,
    /// into \e fineTriangulation through the local template; keeps the fine edges that cross
    /// M = 0 (same sign rule and interpolation as traceManifold). A fine surface piece inside a
    /// coarse simplex none of whose coarse edges crosses is found by the closure rounds
    /// (BatchOptions::closeSurface), not by the coarse trace (facts.md).
    BatchTriangulation batchTriangulate(const manifold::ImplicitFunction &function,
                                        const coxeter::CoxeterTriangulation &fineTriangulation,
                                        const Eigen::MatrixXd &seeds, const BoundsBox &bounds,
                                        const TracingOptions &tracing = {}, const BatchOptions &batch = {});
}  // namespace ompl_infeas::tracing

#endif
