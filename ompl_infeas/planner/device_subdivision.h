#ifndef OMPL_INFEAS_PLANNER_DEVICE_SUBDIVISION_H
#define OMPL_INFEAS_PLANNER_DEVICE_SUBDIVISION_H

#include <cstddef>
#include <memory>
#include <vector>

#include "ompl_infeas/cuda/collision_checker.h"
#include "ompl_infeas/cuda/subdivider.h"
#include "ompl_infeas/tracing/batch_triangulation.h"
#include "ompl_infeas/tracing/subdivision_shares.h"

namespace ompl_infeas::detail
{
    /// \brief Batch triangulation's fine stage on one or more CUDA devices for one cycle: a
    /// cuda::DeviceSubdivider per share (one per entry of the planner's device list, so a device
    /// listed twice holds two), each with the fused check through the collision checker on its
    /// own device, joined by tracing::SubdivisionShares. One share calls its subdivider directly.
    class DeviceSubdivision
    {
    public:
        /// \brief \e checkers: per entry of \e devices, the checker on that device or null (no
        /// fused check: the planner checks the points itself). \e lower and \e width map unit
        /// points to configurations (dimension values each). \e memoryCap: bytes per launch per
        /// share, 0 for the free memory's limit. Throws cuda::CudaError when a subdivider cannot
        /// be made (the caller falls back as for one device).
        DeviceSubdivision(const manifold::RbfView &function, const cuda::SubdivisionGeometry &geometry,
                          const std::vector<int> &devices, const std::vector<cuda::DeviceCollisionChecker *> &checkers,
                          const double *lower, const double *width, std::size_t memoryCap);

        /// \brief Sets \e batch's subdivideBatch and uncoveredBatch to this object's (which must
        /// outlive their use), and its batch size to \e perShare coarse simplices per share.
        void attach(tracing::BatchOptions &batch, std::size_t perShare);

        std::size_t shares() const
        {
            return subdividers_.size();
        }

    private:
        std::vector<std::unique_ptr<cuda::DeviceSubdivider>> subdividers_;
        std::unique_ptr<tracing::SubdivisionShares> joined_;  // with more than one share
        // What attach hands out: share 0's own functions when it is the only one, else joined_'s.
        tracing::SubdivisionShare attached_;
    };
}  // namespace ompl_infeas::detail

#endif
