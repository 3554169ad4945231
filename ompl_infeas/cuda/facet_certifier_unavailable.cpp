// The device facet certifier of a library built without the CUDA backend.
#include "ompl_infeas/cuda/facet_certifier.h"

#include "ompl_infeas/cuda/cuda_error.h"

namespace ompl_infeas::cuda
{
    struct DeviceFacetCertifier::Impl
    {
    };

    DeviceFacetCertifier::DeviceFacetCertifier(const proof::CertificationTables &, int)
    {
        throw CudaError(35, "DeviceFacetCertifier: built without the CUDA backend (OMPL_INFEAS_CUDA=OFF)");
    }
    DeviceFacetCertifier::~DeviceFacetCertifier() = default;
    void DeviceFacetCertifier::examine(const double *, std::size_t, proof::FacetPrecheck *)
    {
    }
    void DeviceFacetCertifier::attachSurface(const proof::SurfaceTables &)
    {
    }
    void DeviceFacetCertifier::examineEdges(std::size_t, std::size_t, std::size_t, proof::EdgePrecheck *)
    {
    }
    int DeviceFacetCertifier::stackDepth()
    {
        return 0;
    }
    double DeviceFacetCertifier::kernelMilliseconds() const
    {
        return 0.0;
    }
}  // namespace ompl_infeas::cuda
