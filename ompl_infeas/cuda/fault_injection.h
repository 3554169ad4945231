#ifndef OMPL_INFEAS_CUDA_FAULT_INJECTION_H
#define OMPL_INFEAS_CUDA_FAULT_INJECTION_H

#include <cstddef>

/// \brief Test-only faults in the CUDA backend: device allocations that fail as out-of-memory
/// and kernel launches that fail, at chosen points, so that tests can show what the backend and
/// the planner do then (smaller batches, the same results, clear errors, a usable planner).
/// Faults are counted from the call that plans them, over all threads; they cost one atomic
/// load per allocation and launch when none is planned. In a build without the CUDA backend
/// nothing is ever allocated or launched, so nothing fires.
namespace ompl_infeas::cuda::testing
{
    /// \brief The device allocations after the next \e after ones, \e count of them, fail with
    /// cudaErrorMemoryAllocation (the backend's CudaError::outOfMemory()).
    void failAllocations(std::size_t after, std::size_t count = 1);

    /// \brief The kernel launch after the next \e after ones fails with cudaErrorLaunchFailure,
    /// as a kernel that faulted would.
    void failLaunch(std::size_t after);

    /// \brief Removes every planned fault and resets the counts.
    void clearFaults();

    /// \brief How many planned faults have fired since the last clearFaults().
    std::size_t faultsFired();

    /// \brief Device allocations and kernel launches counted since the last clearFaults() (a
    /// test's way to place a fault in the middle of a run it measured once).
    std::size_t allocationsSeen();
    std::size_t launchesSeen();
}  // namespace ompl_infeas::cuda::testing

#endif
