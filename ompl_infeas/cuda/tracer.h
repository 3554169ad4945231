#ifndef OMPL_INFEAS_CUDA_TRACER_H
#define OMPL_INFEAS_CUDA_TRACER_H

#include <cstddef>
#include <memory>

#include <Eigen/Core>

#include "ompl_infeas/coxeter/coxeter_triangulation.h"
#include "ompl_infeas/manifold/function_views.h"
#include "ompl_infeas/tracing/manifold_tracer.h"

namespace ompl_infeas::cuda
{
    /// \brief Manifold tracing (tracing::traceManifold) on a CUDA device: the seeds' simplices
    /// are located on the host, then a level-synchronous breadth-first search runs on the
    /// device, one thread per frontier edge, over the shared coface queries (coxeter/queries.h):
    /// each coface edge goes into a device hash set of tested edges (open addressing over the
    /// packed keys, so the set is also the dedupe), M is evaluated once per lattice vertex into a
    /// device hash map (the shared manifold::evaluate, so the values are the CPU's bit for bit),
    /// and the crossings (the shared rule and interpolation, refinement included) come back with
    /// their points. The result equals the CPU tracer's: same edges, same points, same flags.
    ///
    /// Memory: a level's frontier is expanded in pieces sized so that the worst case (every
    /// coface edge new) fits the candidate buffer, and the tables double (rehashed on the device)
    /// before a piece could fill them past half. A table larger than the cap, or a device
    /// allocation that fails, is a CudaError naming the table and the bytes; every CUDA call and
    /// launch is checked. TracingOptions::shouldStop is polled between pieces.
    class DeviceTracer
    {
    public:
        /// \brief Uploads the support vectors and coefficients of \e function (copied). Throws
        /// CudaError when no device is usable or the library was built without the CUDA backend.
        explicit DeviceTracer(const manifold::RbfView &function, int device = 0);
        /// \brief The same for a sphere function (benchmarks compare tracers on spheres).
        explicit DeviceTracer(const manifold::SphereView &function, int device = 0);
        ~DeviceTracer();
        DeviceTracer(const DeviceTracer &) = delete;
        DeviceTracer &operator=(const DeviceTracer &) = delete;

        /// \brief traceManifold's result for the uploaded function (options.threads is ignored,
        /// options.traceWith too). Throws std::invalid_argument when dimensions disagree,
        /// std::out_of_range when a vertex leaves the range of edge keys, CudaError on device
        /// failures.
        tracing::TracedManifold trace(const coxeter::CoxeterTriangulation &triangulation, const Eigen::MatrixXd &seeds,
                                      const tracing::BoundsBox &bounds, const tracing::TracingOptions &options = {});

        /// \brief Device bytes the hash tables and buffers of one trace may use (0: no cap
        /// beyond the device's free memory).
        void setMemoryCap(std::size_t bytes);

        /// \brief Kernel time of the last trace, from CUDA events, in milliseconds, and the
        /// launches it made.
        double lastKernelMilliseconds() const;
        std::size_t lastLaunches() const;

        /// \brief Sets the candidate buffer of one piece, in edge keys (tests use a tiny one to
        /// force many pieces and table growths); 0 restores the default.
        void setPieceCapacity(std::size_t keys);

        struct Impl;

    private:
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_infeas::cuda

#endif
