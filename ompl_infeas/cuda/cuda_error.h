#ifndef OMPL_INFEAS_CUDA_CUDA_ERROR_H
#define OMPL_INFEAS_CUDA_CUDA_ERROR_H

#include <stdexcept>
#include <string>

namespace ompl_infeas::cuda
{
    /// \brief A failed CUDA call or kernel launch. The backend turns every CUDA error into this
    /// exception (never abort()), so callers can fall back to the CPU backend or report it.
    class CudaError : public std::runtime_error
    {
    public:
        /// \brief \e code is the cudaError_t value, \e what names the call and where it was made.
        CudaError(int code, const std::string &what) : std::runtime_error(what), code_(code)
        {
        }

        /// \brief The cudaError_t value (2 is cudaErrorMemoryAllocation).
        int code() const
        {
            return code_;
        }

        /// \brief True for out-of-memory, which callers answer with a smaller batch.
        bool outOfMemory() const
        {
            return code_ == 2;
        }

    private:
        int code_;
    };
}  // namespace ompl_infeas::cuda

#endif
