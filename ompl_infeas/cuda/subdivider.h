#ifndef OMPL_INFEAS_CUDA_SUBDIVIDER_H
#define OMPL_INFEAS_CUDA_SUBDIVIDER_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/manifold/function_views.h"
#include "ompl_infeas/tracing/fine_crossing_batch.h"

namespace ompl_infeas::cuda
{
    class DeviceCollisionChecker;

    /// \brief What a subdivision runs on, as plain arrays: the fine lattice map x = M y + offset
    /// (row-major N x N matrix and its inverse), the subdivision factor k and the bounds box.
    /// cuda/subdivision_geometry.h builds it from a triangulation.
    struct SubdivisionGeometry
    {
        int dimension{0};
        int k{1};
        std::vector<double> matrix, inverse, offset;
        std::vector<double> lower, upper;
    };

    /// \brief Batch triangulation's fine stage on a CUDA device (BatchOptions::subdivideBatch):
    /// one block per coarse simplex evaluates M at the local template's points (the shared
    /// manifold::evaluate, so the values are the CPU's bit for bit) into shared memory, then
    /// tests every template edge and writes the crossings (the shared tracing::fineCrossing:
    /// key, point, bounds flags) through an atomic counter. The host puts them back into the
    /// CPU's order (by simplex, then by template edge), so batch triangulation keeps the same
    /// edges and points on either backend.
    ///
    /// Memory: a launch's output is sized from the crossings per simplex seen so far; a launch
    /// that finds more is rerun with room for all of them. A batch whose buffers would exceed
    /// the free device memory (cudaMemGetInfo) or the cap runs in several launches, and an
    /// out-of-memory answer halves the launch; results do not depend on either. Every CUDA call
    /// and launch is checked (CudaError).
    class DeviceSubdivider
    {
    public:
        /// \brief Uploads the function, the template and the geometry. Throws CudaError without a
        /// usable device or when built without the CUDA backend, std::invalid_argument for
        /// inconsistent geometry.
        DeviceSubdivider(const manifold::RbfView &function, const SubdivisionGeometry &geometry, int device = 0);
        ~DeviceSubdivider();
        DeviceSubdivider(const DeviceSubdivider &) = delete;
        DeviceSubdivider &operator=(const DeviceSubdivider &) = delete;

        /// \brief The crossings of \e count coarse simplices (bases and orders, N values each).
        void subdivide(const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                       tracing::FineCrossingBatch &out);

        /// \brief Batch triangulation's closure test on the device (BatchOptions::uncoveredBatch):
        /// for each fine edge, the least coarse simplex holding one of its fine 2-simplex cofaces
        /// where no coarse simplex holding that coface's coarse face is among the \e processed
        /// ones (the shared tracing::forEachUncoveredCoface), as bases and orders (N each),
        /// possibly repeated. The processed set is one device table (an out-of-memory there is
        /// a CudaError); the edges run in launches sized as subdivide's, halved on an
        /// out-of-memory answer, with the same simplices whatever the split.
        void uncovered(const coxeter::EdgeKey *edges, std::size_t count, const std::int32_t *processedBases,
                       const std::uint8_t *processedOrders, std::size_t processedCount,
                       std::vector<std::int32_t> &bases, std::vector<std::uint8_t> &orders);
        /// \brief Checks every crossing point on the device right after it is found (the fused
        /// check): the points, mapped to lower + u * width (dimension values each, copied), go
        /// through \e checker's kernel in device memory and only a byte per point more comes back
        /// (FineCrossingBatch::collides). \e checker must outlive this object; null turns it off.
        void checkPointsWith(DeviceCollisionChecker *checker, const double *lower, const double *width);
        /// \brief Device bytes one launch may use at most (0: only the free memory limits it).
        void setMemoryCap(std::size_t bytes);
        /// \brief The device it runs on. Every call makes it current for the calling thread
        /// while it lasts, so one object may be called from any thread (one at a time).
        int device() const;
        /// \brief Launches made by the last subdivide or uncovered call (more than one when split or rerun).
        std::size_t lastLaunches() const;
        /// \brief Kernel time of the last subdivide or uncovered call, from CUDA events, in milliseconds.
        double lastKernelMilliseconds() const;

        struct Impl;

    private:
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_infeas::cuda

#endif
