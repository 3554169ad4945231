#ifndef OMPL_INFEAS_CUDA_RBF_EVALUATOR_H
#define OMPL_INFEAS_CUDA_RBF_EVALUATOR_H

#include <cstddef>
#include <memory>

#include "ompl_infeas/manifold/function_views.h"

namespace ompl_infeas::cuda
{
    /// \brief Evaluates an RBF decision function (the learned manifold M) at many points on a
    /// CUDA device, one thread per point over the shared manifold::evaluate code (the portable
    /// exp, double precision, no FMA contraction), so that every value equals the CPU's bit for
    /// bit. Batch triangulation uses it for the values at fine vertices, its largest cost.
    /// Calls from several threads are serialised.
    class DeviceRbfEvaluator
    {
    public:
        /// \brief Uploads the support vectors and coefficients of \e function (RbfFunction::view();
        /// copied, so the view need not outlive the call). Throws CudaError when no device is
        /// usable or the library was built without the CUDA backend.
        explicit DeviceRbfEvaluator(const manifold::RbfView &function, int device = 0);
        ~DeviceRbfEvaluator();
        DeviceRbfEvaluator(const DeviceRbfEvaluator &) = delete;
        DeviceRbfEvaluator &operator=(const DeviceRbfEvaluator &) = delete;

        /// \brief values[k] = M(point k) for \e count points (row-major). Batches are sized to
        /// the device memory; an out-of-memory answer halves the batch before it is an error.
        void values(const double *points, std::size_t count, double *values);

        int dimension() const;
        /// \brief Kernel time of the last values call, from CUDA events, in milliseconds.
        double lastKernelMilliseconds() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_infeas::cuda

#endif
