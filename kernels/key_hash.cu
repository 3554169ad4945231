#include "key_hash.h"

#include "cuda_check.h"
#include "device_buffer.h"
#include "ompl_infeas/core/key_hash.h"

namespace ompl_infeas::cuda::detail
{
    namespace
    {
        __global__ void mixKeysKernel(const std::uint64_t *keys, std::uint64_t *hashes, std::size_t count)
        {
            const std::size_t stride = static_cast<std::size_t>(gridDim.x) * blockDim.x;
            for (std::size_t i = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x; i < count;
                 i += stride)
                hashes[i] = mixKey(keys[i]);
        }
    }  // namespace

    void mixKeysOnDevice(const std::uint64_t *keys, std::uint64_t *hashes, std::size_t count)
    {
        if (count == 0)
            return;
        DeviceBuffer<std::uint64_t> in(count), out(count);
        in.upload(keys, count);
        constexpr int block = 256;
        const std::size_t wanted = (count + block - 1) / block;
        const int grid = static_cast<int>(wanted < 65535 ? wanted : 65535);
        mixKeysKernel<<<grid, block>>>(in.data(), out.data(), count);
        OMPL_INFEAS_CUDA_CHECK_LAUNCH("mixKeysKernel");
        OMPL_INFEAS_CUDA_CHECK(cudaDeviceSynchronize());
        out.download(hashes, count);
    }
}  // namespace ompl_infeas::cuda::detail
