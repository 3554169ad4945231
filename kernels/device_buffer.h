// Owning, typed device allocation: freed on every path out of a backend call, exceptions included.
#ifndef OMPL_INFEAS_KERNELS_DEVICE_BUFFER_H
#define OMPL_INFEAS_KERNELS_DEVICE_BUFFER_H

#include <cstddef>
#include <utility>

#include "cuda_check.h"

namespace ompl_infeas::cuda::detail
{
    template <typename T>
    class DeviceBuffer
    {
    public:
        DeviceBuffer() = default;
        explicit DeviceBuffer(std::size_t count) : count_(count)
        {
            if (count_ > 0)
                OMPL_INFEAS_CUDA_CHECK(deviceMalloc(reinterpret_cast<void **>(&data_), count_ * sizeof(T)));
        }
        DeviceBuffer(const DeviceBuffer &) = delete;
        DeviceBuffer &operator=(const DeviceBuffer &) = delete;
        DeviceBuffer(DeviceBuffer &&other) noexcept
          : data_(std::exchange(other.data_, nullptr)), count_(std::exchange(other.count_, 0))
        {
        }
        DeviceBuffer &operator=(DeviceBuffer &&other) noexcept
        {
            std::swap(data_, other.data_);
            std::swap(count_, other.count_);
            return *this;
        }
        ~DeviceBuffer()
        {
            // A destructor cannot throw; a failed free here means the context is already broken,
            // and the call that broke it has thrown already.
            if (data_ != nullptr)
                (void)cudaFree(data_);
        }

        T *data() const
        {
            return data_;
        }
        std::size_t size() const
        {
            return count_;
        }

        void upload(const T *host, std::size_t count)
        {
            OMPL_INFEAS_CUDA_CHECK(cudaMemcpy(data_, host, count * sizeof(T), cudaMemcpyHostToDevice));
        }
        void download(T *host, std::size_t count) const
        {
            OMPL_INFEAS_CUDA_CHECK(cudaMemcpy(host, data_, count * sizeof(T), cudaMemcpyDeviceToHost));
        }

    private:
        T *data_{nullptr};
        std::size_t count_{0};
    };
}  // namespace ompl_infeas::cuda::detail

#endif
