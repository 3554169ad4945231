// Facet certification's kernel: one thread per facet walks its pieces with the shared
// examination (proof/piece_certifier.h) on a fixed-depth stack in local memory, and writes
// whether it certified every piece, with the walk's counts. Facets it does not certify go back
// to the CPU, which decides them; so the certification is the CPU's, faster.
#include "ompl_infeas/cuda/facet_certifier.h"

#include <mutex>
#include <string>
#include <vector>

#include "batched_launch.h"
#include "cuda_check.h"
#include "device_buffer.h"
#include "device_scene.h"
#include "ompl_infeas/proof/piece_certifier.h"

namespace ompl_infeas::cuda
{
    namespace
    {
        constexpr int kBlock = 64;
        constexpr std::size_t kStartCapacity = std::size_t{1} << 18;

        template <int N>
        __global__ void examineFacetsKernel(proof::PieceGeometry<N> geometry, proof::PieceSettings settings,
                                            const double *simplices, std::size_t count, proof::FacetPrecheck *out)
        {
            const std::size_t stride = static_cast<std::size_t>(gridDim.x) * blockDim.x;
            for (std::size_t i = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x; i < count;
                 i += stride)
                out[i] = proof::precheckFacet<N>(geometry, settings, simplices + i * (N + 1) * (N + 1));
        }

        template <class T>
        detail::DeviceBuffer<T> uploaded(const std::vector<T> &host)
        {
            return detail::uploaded(host.data(), host.size());
        }
    }  // namespace

    struct DeviceFacetCertifier::Impl
    {
        int device{0};
        proof::CertificationTables tables;  // host copies; view and pointers below are the device's
        detail::DeviceScene deviceScene;
        detail::DeviceBuffer<double> unitSpeed, curvature;
        std::size_t capacity{kStartCapacity};
        double kernelMilliseconds{0.0};
        std::mutex turn;  // one batch at a time on the device

        // The host's geometry with the device's copies of the arrays it points at.
        template <int N>
        proof::PieceGeometry<N> geometry() const
        {
            proof::PieceGeometry<N> g = proof::pieceGeometry<N>(tables);
            g.view = deviceScene.view;
            g.unitSpeed = unitSpeed.data();
            g.curvature = curvature.data();
            return g;
        }

        template <int N>
        void run(const double *simplices, std::size_t count, proof::FacetPrecheck *out)
        {
            const proof::PieceGeometry<N> g = geometry<N>();
            const proof::PieceSettings settings = tables.settings;
            kernelMilliseconds += detail::runInBatches(
                simplices, static_cast<std::size_t>((N + 1) * (N + 1)), out, count, capacity, kBlock,
                [&](const double *in, std::size_t items, proof::FacetPrecheck *results, int grid) {
                    examineFacetsKernel<N><<<grid, kBlock>>>(g, settings, in, items, results);
                    OMPL_INFEAS_CUDA_CHECK_LAUNCH("examineFacetsKernel");
                });
        }
    };

    DeviceFacetCertifier::DeviceFacetCertifier(const proof::CertificationTables &tables, int device) : impl_(new Impl)
    {
        if (tables.dimension < 2 || tables.dimension > 8)
            throw CudaError(1, "DeviceFacetCertifier: dimension " + std::to_string(tables.dimension) +
                                   ", expected 2 to 8");
        detail::selectDevice(device, "DeviceFacetCertifier");
        Impl &d = *impl_;
        d.device = device;
        d.tables = tables;
        d.deviceScene = detail::uploadScene(tables.view);
        d.unitSpeed = uploaded(tables.unitSpeed);
        d.curvature = uploaded(tables.curvature);
    }

    DeviceFacetCertifier::~DeviceFacetCertifier()
    {
        detail::releaseOnDevice(impl_ != nullptr ? impl_->device : 0, impl_);
    }

    void DeviceFacetCertifier::examine(const double *simplices, std::size_t count, proof::FacetPrecheck *out)
    {
        if (count == 0)
            return;
        Impl &d = *impl_;
        const std::lock_guard<std::mutex> lock(d.turn);
        detail::DeviceScope scope(d.device);
        switch (d.tables.dimension)
        {
            case 2:
                return d.run<2>(simplices, count, out);
            case 3:
                return d.run<3>(simplices, count, out);
            case 4:
                return d.run<4>(simplices, count, out);
            case 5:
                return d.run<5>(simplices, count, out);
            case 6:
                return d.run<6>(simplices, count, out);
            case 7:
                return d.run<7>(simplices, count, out);
            default:
                return d.run<8>(simplices, count, out);
        }
    }

    int DeviceFacetCertifier::stackDepth()
    {
        return proof::kPrecheckStackDepth;
    }

    double DeviceFacetCertifier::kernelMilliseconds() const
    {
        return impl_->kernelMilliseconds;
    }
}  // namespace ompl_infeas::cuda
