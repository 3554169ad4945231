#ifndef OMPL_INFEAS_SCENE_LIMITS_H
#define OMPL_INFEAS_SCENE_LIMITS_H

#include "ompl_infeas/core/host_device.h"

namespace ompl_infeas::scene
{
    /// \brief True when lower[i] <= q[i] <= upper[i] for all i (NaN is outside). Shared by the
    /// CPU checker and the CUDA kernel: outside the joint limits is a collision for proofs.
    template <class Real>
    OMPL_INFEAS_HD inline bool insideLimits(const Real *lower, const Real *upper, const Real *q, int n)
    {
        for (int i = 0; i < n; ++i)
            if (!(q[i] >= lower[i] && q[i] <= upper[i]))
                return false;
        return true;
    }
}  // namespace ompl_infeas::scene

#endif
