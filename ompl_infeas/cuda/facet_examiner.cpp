// The CUDA backend's batch examiner for facet certification (CertificationOptions::batchExaminer).
#include <memory>

#include "ompl_infeas/cuda/facet_certifier.h"

namespace ompl_infeas::cuda
{
    std::function<proof::FacetBatchExaminer(const proof::CertificationTables &)> deviceFacetExaminer(int device)
    {
        return [device](const proof::CertificationTables &tables) -> proof::FacetBatchExaminer {
            // Shared: the examiner is copied into each worker's use and outlives none of them.
            auto certifier = std::make_shared<DeviceFacetCertifier>(tables, device);
            return [certifier](const double *simplices, std::size_t count, proof::FacetPrecheck *out) {
                certifier->examine(simplices, count, out);
            };
        };
    }

    std::function<proof::EdgeBatchExaminer(const proof::CertificationTables &, const proof::SurfaceTables &)>
    deviceEdgeExaminer(int device)
    {
        return [device](const proof::CertificationTables &tables,
                        const proof::SurfaceTables &surface) -> proof::EdgeBatchExaminer {
            auto certifier = std::make_shared<DeviceFacetCertifier>(tables, device);
            certifier->attachSurface(surface);
            return [certifier](std::size_t first, std::size_t count, std::size_t stride, proof::EdgePrecheck *out) {
                certifier->examineEdges(first, count, stride, out);
            };
        };
    }
}  // namespace ompl_infeas::cuda
