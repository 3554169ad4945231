// The device tracer's state and one trace request as plain data, between the host-compiled
// front end (tracer.cpp, which speaks Eigen) and the kernels (tracer.cu, which do not).
#ifndef OMPL_INFEAS_KERNELS_DEVICE_TRACE_H
#define OMPL_INFEAS_KERNELS_DEVICE_TRACE_H

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "device_buffer.h"
#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/manifold/function_views.h"

namespace ompl_infeas::cuda::detail
{
    /// The device tables and buffers of a trace (tracer.cu), kept between the traces of one
    /// DeviceTracer: the pilot traces of the edge budget and the trace after them would
    /// otherwise pay some fifty allocations and frees each, more than a small trace's kernels.
    struct TraceScratch;
    struct TraceScratchDeleter
    {
        void operator()(TraceScratch *scratch) const;
    };

    /// What a DeviceTracer keeps between traces: the function on the device, the limits and
    /// the scratch memory.
    struct TracerState
    {
        std::unique_ptr<TraceScratch, TraceScratchDeleter> scratch;
        DeviceBuffer<double> supportVectors, coefficients, centre;
        bool isSphere{false};
        manifold::RbfView rbf{};
        manifold::SphereView sphere{};
        std::size_t cap{0};
        std::size_t pieceKeys{0};
        double milliseconds{0.0};
        std::size_t launches{0};
    };

    /// One trace: the lattice map (row-major matrix and inverse, offset), the bounds box, the
    /// seeds (row-major) and TracingOptions' settings.
    struct TraceRequest
    {
        int dimension{0};
        std::vector<double> matrix, inverse, offset, lower, upper, seeds;
        std::size_t seedCount{0};
        bool refine{false};
        double refineTolerance{0.0};
        int refineIterations{0};
        std::size_t maxEdges{0};
        std::function<bool()> shouldStop;
    };

    /// TracedManifold's content, sorted by key unless truncated.
    struct TraceResult
    {
        std::vector<coxeter::EdgeKey> edges;
        std::vector<double> points;
        bool leavesBounds{false};
        bool truncated{false};
        std::size_t seedsLocated{0}, levels{0}, edgesTested{0}, functionEvaluations{0}, edgesBeyondBounds{0};
    };

    /// The default candidate buffer of one piece, in keys.
    constexpr std::size_t kDefaultPieceKeys = std::size_t{1} << 22;  // 64 MiB

    /// Runs the trace on the current device (tracer.cu).
    TraceResult traceOnDevice(TracerState &state, const TraceRequest &request);
}  // namespace ompl_infeas::cuda::detail

#endif
