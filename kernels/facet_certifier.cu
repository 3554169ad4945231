// Facet certification's kernel: one thread per facet walks its pieces with the shared
// examination (proof/piece_certifier.h) on a fixed-depth stack in local memory, and writes
// whether it certified every piece, with the walk's counts. Facets it does not certify go back
// to the CPU, which decides them; so the certification is the CPU's, faster.
#include "ompl_infeas/cuda/facet_certifier.h"

#include <algorithm>
#include <mutex>
#include <string>
#include <vector>

#include "batched_launch.h"
#include "cuda_check.h"
#include "device_buffer.h"
#include "device_scene.h"
#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/proof/edge_precheck.h"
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

        template <int N>
        __global__ void examineEdgesKernel(proof::PieceGeometry<N> geometry, proof::PieceSettings settings,
                                           coxeter::LatticeMap<N> map, manifold::RbfView function,
                                           const coxeter::EdgeKey *edges, std::size_t edgeCount, std::size_t first,
                                           std::size_t count, std::size_t stride, proof::EdgePrecheck *out)
        {
            const std::size_t step = static_cast<std::size_t>(gridDim.x) * blockDim.x;
            for (std::size_t i = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x; i < count; i += step)
                out[i] = (first + i) % stride != 0 ? proof::EdgePrecheck{}
                                                   : proof::precheckEdge<N>(geometry, settings, map, function, edges,
                                                                            edgeCount, first + i);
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
        // The attached surface: the host's tables, and the device's copies of its arrays.
        proof::SurfaceTables surface;
        detail::DeviceBuffer<double> centres, coefficients;
        detail::DeviceBuffer<coxeter::EdgeKey> edges;
        bool surfaceAttached{false};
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
        void runEdges(std::size_t first, std::size_t count, std::size_t stride, proof::EdgePrecheck *out)
        {
            const proof::PieceGeometry<N> g = geometry<N>();
            const proof::PieceSettings settings = tables.settings;
            const coxeter::LatticeMap<N> map = proof::latticeMapOf<N>(surface);
            manifold::RbfView f = surface.function;
            f.supportVectors = centres.data();
            f.coefficients = coefficients.data();
            detail::DeviceBuffer<proof::EdgePrecheck> results(count);
            const std::size_t blocks = (count + kBlock - 1) / kBlock;
            const int grid = static_cast<int>(std::min<std::size_t>(blocks, 1u << 20));
            detail::LaunchTimer timer;
            timer.start();
            examineEdgesKernel<N><<<grid, kBlock>>>(g, settings, map, f, edges.data(), surface.edgeCount, first, count,
                                                    stride, results.data());
            OMPL_INFEAS_CUDA_CHECK_LAUNCH("examineEdgesKernel");
            kernelMilliseconds += timer.stop();
            results.download(out, count);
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
        coxeter::dispatchDimension(d.tables.dimension,
                                   [&](auto n) { d.template run<decltype(n)::value>(simplices, count, out); });
    }

    void DeviceFacetCertifier::attachSurface(const proof::SurfaceTables &surface)
    {
        Impl &d = *impl_;
        if (surface.dimension != d.tables.dimension)
            throw CudaError(1, "DeviceFacetCertifier: a surface of dimension " + std::to_string(surface.dimension) +
                                   " for tables of dimension " + std::to_string(d.tables.dimension));
        const std::lock_guard<std::mutex> lock(d.turn);
        detail::DeviceScope scope(d.device);
        const manifold::RbfView &f = surface.function;
        const auto rows = static_cast<std::size_t>(manifold::centreCount(f));
        d.centres = detail::uploaded(f.supportVectors, rows * static_cast<std::size_t>(f.dimension));
        d.coefficients = detail::uploaded(f.coefficients, rows);
        d.edges = detail::uploaded(surface.edges, surface.edgeCount);
        d.surface = surface;
        d.surfaceAttached = true;
    }

    void DeviceFacetCertifier::examineEdges(std::size_t first, std::size_t count, std::size_t stride,
                                            proof::EdgePrecheck *out)
    {
        Impl &d = *impl_;
        if (!d.surfaceAttached)
            throw CudaError(1, "DeviceFacetCertifier::examineEdges: no surface attached (attachSurface first)");
        if (count == 0)
            return;
        if (stride == 0 || first + count > d.surface.edgeCount)
            throw CudaError(1, "DeviceFacetCertifier::examineEdges: edges " + std::to_string(first) + " + " +
                                   std::to_string(count) + " of " + std::to_string(d.surface.edgeCount) +
                                   ", stride " + std::to_string(stride));
        const std::lock_guard<std::mutex> lock(d.turn);
        detail::DeviceScope scope(d.device);
        coxeter::dispatchDimension(d.tables.dimension,
                                   [&](auto n) { d.template runEdges<decltype(n)::value>(first, count, stride, out); });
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
