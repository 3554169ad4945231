// cuda/fault_injection.h in a library built without the CUDA backend: nothing is allocated on
// or launched to a device, so nothing is counted and no fault can fire.
#include "ompl_infeas/cuda/fault_injection.h"

namespace ompl_infeas::cuda::testing
{
    void failAllocations(std::size_t, std::size_t)
    {
    }

    void failLaunch(std::size_t)
    {
    }

    void clearFaults()
    {
    }

    std::size_t faultsFired()
    {
        return 0;
    }

    std::size_t allocationsSeen()
    {
        return 0;
    }

    std::size_t launchesSeen()
    {
        return 0;
    }
}  // namespace ompl_infeas::cuda::testing
