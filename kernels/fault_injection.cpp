// The counters behind cuda/fault_injection.h, consulted by the backend's allocation and launch
// checks (cuda_check.h).
#include "ompl_infeas/cuda/fault_injection.h"

#include <atomic>
#include <cstdint>
#include <limits>

#include "cuda_check.h"

namespace ompl_infeas::cuda
{
    namespace
    {
        constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();

        struct Plan
        {
            std::atomic<bool> armed{false};  // the fast path: nothing planned
            std::atomic<std::uint64_t> allocations{0}, launches{0}, fired{0};
            std::atomic<std::uint64_t> allocationFrom{kNever}, allocationTo{kNever}, launchAt{kNever};
        };

        Plan &plan()
        {
            static Plan p;
            return p;
        }
    }  // namespace

    namespace testing
    {
        void failAllocations(std::size_t after, std::size_t count)
        {
            Plan &p = plan();
            const std::uint64_t seen = p.allocations.load();
            p.allocationFrom = seen + after;
            p.allocationTo = seen + after + count;
            p.armed = true;
        }

        void failLaunch(std::size_t after)
        {
            Plan &p = plan();
            p.launchAt = p.launches.load() + after;
            p.armed = true;
        }

        void clearFaults()
        {
            Plan &p = plan();
            p.armed = false;
            p.allocationFrom = p.allocationTo = p.launchAt = kNever;
            p.allocations = p.launches = p.fired = 0;
        }

        std::size_t faultsFired()
        {
            return static_cast<std::size_t>(plan().fired.load());
        }

        std::size_t allocationsSeen()
        {
            return static_cast<std::size_t>(plan().allocations.load());
        }

        std::size_t launchesSeen()
        {
            return static_cast<std::size_t>(plan().launches.load());
        }
    }  // namespace testing

    namespace detail
    {
        cudaError_t deviceMalloc(void **pointer, std::size_t bytes)
        {
            Plan &p = plan();
            const std::uint64_t index = p.allocations.fetch_add(1);
            if (p.armed.load(std::memory_order_relaxed) && index >= p.allocationFrom && index < p.allocationTo)
            {
                ++p.fired;
                *pointer = nullptr;
                return cudaErrorMemoryAllocation;
            }
            return cudaMalloc(pointer, bytes);
        }

        cudaError_t launchStatus()
        {
            Plan &p = plan();
            const std::uint64_t index = p.launches.fetch_add(1);
            const cudaError_t status = cudaGetLastError();
            if (status == cudaSuccess && p.armed.load(std::memory_order_relaxed) && index == p.launchAt)
            {
                ++p.fired;
                return cudaErrorLaunchFailure;
            }
            return status;
        }
    }  // namespace detail
}  // namespace ompl_infeas::cuda
