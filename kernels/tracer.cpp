// DeviceTracer's front end, compiled by the host compiler: it turns the Eigen-typed request into
// plain arrays for the kernels (tracer.cu) and their result back into a TracedManifold.
#include "ompl_infeas/cuda/tracer.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include "cuda_check.h"
#include "device_trace.h"
#include "ompl_infeas/cuda/subdivision_geometry.h"

namespace ompl_infeas::cuda
{
    struct DeviceTracer::Impl
    {
        detail::TracerState state;
    };

    DeviceTracer::DeviceTracer(const manifold::RbfView &function, int device) : impl_(std::make_unique<Impl>())
    {
        detail::selectDevice(device, "DeviceTracer");
        detail::TracerState &s = impl_->state;
        const auto rows = static_cast<std::size_t>(manifold::centreCount(function));
        const auto n = static_cast<std::size_t>(function.dimension);
        s.supportVectors = detail::DeviceBuffer<double>(rows * n);
        s.coefficients = detail::DeviceBuffer<double>(rows);
        if (rows > 0)
        {
            s.supportVectors.upload(function.supportVectors, rows * n);
            s.coefficients.upload(function.coefficients, rows);
        }
        s.rbf = function;
        s.rbf.supportVectors = s.supportVectors.data();
        s.rbf.coefficients = s.coefficients.data();
    }

    DeviceTracer::DeviceTracer(const manifold::SphereView &function, int device) : impl_(std::make_unique<Impl>())
    {
        detail::selectDevice(device, "DeviceTracer");
        detail::TracerState &s = impl_->state;
        const auto n = static_cast<std::size_t>(function.dimension);
        s.centre = detail::DeviceBuffer<double>(n);
        s.centre.upload(function.centre, n);
        s.isSphere = true;
        s.sphere = function;
        s.sphere.centre = s.centre.data();
    }

    DeviceTracer::~DeviceTracer() = default;

    tracing::TracedManifold DeviceTracer::trace(const coxeter::CoxeterTriangulation &triangulation,
                                                const Eigen::MatrixXd &seeds, const tracing::BoundsBox &bounds,
                                                const tracing::TracingOptions &options)
    {
        detail::TracerState &s = impl_->state;
        const int n = triangulation.dimension();
        const int functionDimension = s.isSphere ? s.sphere.dimension : s.rbf.dimension;
        if (functionDimension != n || seeds.cols() != n || bounds.lower.size() != n || bounds.upper.size() != n)
            throw std::invalid_argument("DeviceTracer::trace: the function (" + std::to_string(functionDimension) +
                                        "), seeds (" + std::to_string(seeds.cols()) + "), bounds (" +
                                        std::to_string(bounds.lower.size()) + ", " + std::to_string(bounds.upper.size()) +
                                        ") and triangulation (" + std::to_string(n) + ") must share one dimension");
        const auto start = std::chrono::steady_clock::now();
        detail::TraceRequest request;
        request.dimension = n;
        // The CPU tracer's own lattice map (inverse included), so that both compute the same
        // vertex coordinates; k does not matter here.
        SubdivisionGeometry geometry = subdivisionGeometry(triangulation, 1, bounds);
        request.matrix = std::move(geometry.matrix);
        request.inverse = std::move(geometry.inverse);
        request.offset = std::move(geometry.offset);
        request.lower = std::move(geometry.lower);
        request.upper = std::move(geometry.upper);
        request.seedCount = static_cast<std::size_t>(seeds.rows());
        request.seeds.resize(request.seedCount * static_cast<std::size_t>(n));
        for (Eigen::Index r = 0; r < seeds.rows(); ++r)
            for (int i = 0; i < n; ++i)
                request.seeds[static_cast<std::size_t>(r) * n + i] = seeds(r, i);
        request.refine = options.refinePoints;
        request.refineTolerance = options.refineTolerance;
        request.refineIterations = options.refineIterations;
        request.maxEdges = options.maxEdges;
        request.shouldStop = options.shouldStop;

        s.milliseconds = 0.0;
        s.launches = 0;
        detail::TraceResult result = detail::traceOnDevice(s, request);
        tracing::TracedManifold traced;
        traced.dimension = n;
        traced.edges = std::move(result.edges);
        traced.points = std::move(result.points);
        traced.leavesBounds = result.leavesBounds;
        traced.truncated = result.truncated;
        traced.statistics.seeds = request.seedCount;
        traced.statistics.seedsLocated = result.seedsLocated;
        traced.statistics.levels = result.levels;
        traced.statistics.edgesTested = result.edgesTested;
        traced.statistics.functionEvaluations = result.functionEvaluations;
        traced.statistics.edgesBeyondBounds = result.edgesBeyondBounds;
        traced.statistics.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return traced;
    }

    void DeviceTracer::setMemoryCap(std::size_t bytes)
    {
        impl_->state.cap = bytes;
    }

    double DeviceTracer::lastKernelMilliseconds() const
    {
        return impl_->state.milliseconds;
    }

    std::size_t DeviceTracer::lastLaunches() const
    {
        return impl_->state.launches;
    }

    void DeviceTracer::setPieceCapacity(std::size_t keys)
    {
        impl_->state.pieceKeys = keys;
    }
}  // namespace ompl_infeas::cuda
