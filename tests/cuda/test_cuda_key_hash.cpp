// The CPU backend is the reference the GPU must match exactly: the shared mixKey, run by a kernel,
// gives the host's value for every key.
#include <cstdint>
#include <random>
#include <vector>

#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/core/config.h"
#include "ompl_infeas/core/key_hash.h"
#include "ompl_infeas/cuda/devices.h"
#if OMPL_INFEAS_WITH_CUDA
#include "key_hash.h"
#endif

TEST_CASE("mixKey on the GPU equals mixKey on the CPU", "[cuda][hash]")
{
    if (!ompl_infeas::cuda::available())
        SKIP("no usable CUDA device: " << ompl_infeas::cuda::queryDevices().whyNone);
#if OMPL_INFEAS_WITH_CUDA
    // Sequential keys (how lattice keys look) and random ones, with a count that is not a
    // multiple of the block size, so the grid-stride tail is exercised.
    const std::size_t count = (std::size_t{1} << 21) + 37;
    std::vector<std::uint64_t> keys(count);
    std::mt19937_64 random(20261213);
    for (std::size_t i = 0; i < count; ++i)
        keys[i] = i % 2 == 0 ? i : random();
    std::vector<std::uint64_t> gpu(count, 0);
    ompl_infeas::cuda::detail::mixKeysOnDevice(keys.data(), gpu.data(), count);
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < count; ++i)
        mismatches += gpu[i] != ompl_infeas::mixKey(keys[i]) ? 1 : 0;
    CHECK(mismatches == 0);
#endif
}
