// Host entry point of the key-hash kernel (internal to the CUDA backend; tests call it to prove
// that host and device compute the shared mixKey bit for bit).
#ifndef OMPL_INFEAS_KERNELS_KEY_HASH_H
#define OMPL_INFEAS_KERNELS_KEY_HASH_H

#include <cstddef>
#include <cstdint>

namespace ompl_infeas::cuda::detail
{
    /// Hashes \e count keys with mixKey on the current device. Throws CudaError on any failure.
    void mixKeysOnDevice(const std::uint64_t *keys, std::uint64_t *hashes, std::size_t count);
}  // namespace ompl_infeas::cuda::detail

#endif
