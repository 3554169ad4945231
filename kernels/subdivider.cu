// Batch triangulation's fine stage: a thin kernel over the shared template, crossing and RBF
// code (subdivision_template.h, fine_crossing.h, function_views.h); the host side sizes the
// launches to the device memory and restores the CPU's order.
#include "ompl_infeas/cuda/subdivider.h"

#include "ompl_infeas/cuda/collision_checker.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "batched_launch.h"
#include "cuda_check.h"
#include "device_buffer.h"
#include "device_key_table.cuh"
#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/tracing/coarse_cover.h"
#include "ompl_infeas/tracing/fine_crossing.h"
#include "ompl_infeas/tracing/subdivision_template.h"

namespace ompl_infeas::cuda
{
    namespace
    {
        template <int N>
        struct KernelInput
        {
            coxeter::LatticeMap<N> map;
            tracing::BoundsTest<N> bounds;
            manifold::RbfView function;
            int k;
            const coxeter::Vertex<N> *points;
            int pointCount;
            const typename tracing::SubdivisionTemplate<N>::LocalEdge *edges;
            int edgeCount;
        };

        struct KernelOutput
        {
            coxeter::EdgeKey *keys;
            double *points;
            std::uint8_t *flags;
            unsigned long long *order;  // simplex * edgeCount + template edge
            unsigned long long *counter;
            unsigned long long capacity;
            int *keyOverflow;
        };

        template <int N>
        __global__ void subdivideKernel(KernelInput<N> in, const std::int32_t *bases, const std::uint8_t *orders,
                                        unsigned long long count, KernelOutput out)
        {
            extern __shared__ double values[];  // M at the template's points of this block's simplex
            for (unsigned long long s = blockIdx.x; s < count; s += gridDim.x)
            {
                coxeter::Vertex<N> base;
                std::uint8_t order[N];
                for (int i = 0; i < N; ++i)
                {
                    base.c[i] = bases[s * N + i];
                    order[i] = orders[s * N + i];
                }
                for (int p = threadIdx.x; p < in.pointCount; p += blockDim.x)
                {
                    double x[N];
                    coxeter::cartesian<N>(in.map, tracing::toFine<N>(in.points[p], base, order, in.k), x);
                    values[p] = manifold::evaluate(in.function, x);
                }
                __syncthreads();
                for (int e = threadIdx.x; e < in.edgeCount; e += blockDim.x)
                {
                    const auto edge = in.edges[e];
                    const double f0 = values[edge.from], f1 = values[edge.to];
                    if (!tracing::crosses(f0, f1))
                        continue;
                    tracing::FineCrossing<N> x;
                    if (!tracing::fineCrossing<N>(in.map, in.bounds, tracing::toFine<N>(in.points[edge.from], base, order, in.k),
                                                  tracing::toFine<N>(in.points[edge.to], base, order, in.k),
                                                  tracing::toFineMask<N>(edge.mask, order), f0, f1, x))
                        atomicExch(out.keyOverflow, 1);
                    const unsigned long long slot = atomicAdd(out.counter, 1ULL);
                    if (slot >= out.capacity)
                        continue;  // counted: the host reruns the launch with room for all
                    out.keys[slot] = x.key;
                    for (int i = 0; i < N; ++i)
                        out.points[slot * N + i] = x.point[i];
                    out.flags[slot] = static_cast<std::uint8_t>((x.outsideBox ? 1u : 0u) | (x.beyondMargin ? 2u : 0u));
                    out.order[slot] = s * static_cast<unsigned long long>(in.edgeCount) + static_cast<unsigned long long>(e);
                }
                __syncthreads();  // the next simplex overwrites values
            }
        }

        // The simplices a subdivide call gets join the set of processed coarse simplices, which
        // the closure test asks.
        template <int N>
        __global__ void rememberSimplicesKernel(const std::int32_t *bases, const std::uint8_t *orders,
                                                unsigned long long count, detail::KeyTableView processed,
                                                int *problems)
        {
            const unsigned long long s = static_cast<unsigned long long>(blockIdx.x) * blockDim.x + threadIdx.x;
            if (s >= count)
                return;
            tracing::CoarseSimplex<N> c;
            for (int i = 0; i < N; ++i)
            {
                c.base.c[i] = bases[s * N + i];
                c.order[i] = orders[s * N + i];
            }
            coxeter::EdgeKey key;
            if (!tracing::packCoarseSimplex<N>(c, key))
            {
                atomicOr(problems, 1);
                return;
            }
            bool inserted = false;
            if (detail::tableInsert(processed, key, inserted) == detail::kNoSlot)
                atomicOr(problems, 2);
        }

        // One thread per fine edge: the shared closure test against the processed set.
        template <int N>
        __global__ void uncoveredKernel(const coxeter::EdgeKey *edges, unsigned long long count, int k,
                                        detail::KeyTableView processed, std::int32_t *bases, std::uint8_t *orders,
                                        unsigned long long *found, unsigned long long capacity, int *problems)
        {
            const unsigned long long i = static_cast<unsigned long long>(blockIdx.x) * blockDim.x + threadIdx.x;
            if (i >= count)
                return;
            const coxeter::Edge<N> e = coxeter::unpackEdgeKey<N>(edges[i]);
            tracing::forEachUncoveredCoface<N>(
                e, k,
                [&](const tracing::CoarseSimplex<N> &c) {
                    coxeter::EdgeKey key;
                    // A simplex whose key does not fit was never inserted (that was reported).
                    return tracing::packCoarseSimplex<N>(c, key) && detail::tableFind(processed, key) != detail::kNoSlot;
                },
                [&](const tracing::CoarseSimplex<N> &c) {
                    const unsigned long long at = atomicAdd(found, 1ULL);
                    if (at >= capacity)
                        return;  // counted: the host reruns with room for all
                    for (int d = 0; d < N; ++d)
                    {
                        bases[at * N + d] = c.base.c[d];
                        orders[at * N + d] = c.order[d];
                    }
                });
        }

        struct ArrayView
        {
            const double *p;
            double operator()(int i) const
            {
                return p[i];
            }
        };

        constexpr int kBlock = 128;
        constexpr std::size_t kMaxGrid = 1u << 20;
    }  // namespace

    struct DeviceSubdivider::Impl
    {
        virtual ~Impl() = default;
        virtual void subdivide(const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                               tracing::FineCrossingBatch &out) = 0;
        virtual void uncovered(const coxeter::EdgeKey *edges, std::size_t count, const std::int32_t *processedBases,
                               const std::uint8_t *processedOrders, std::size_t processedCount,
                               std::vector<std::int32_t> &bases, std::vector<std::uint8_t> &orders) = 0;
        int dimension{0};
        int device{0};
        std::size_t cap{0};
        std::size_t launches{0};
        DeviceCollisionChecker *checker{nullptr};
        std::vector<double> checkLower, checkWidth;
        double milliseconds{0.0};
    };

    namespace
    {
        template <int N>
        class SubdividerN final : public DeviceSubdivider::Impl
        {
        public:
            SubdividerN(const manifold::RbfView &function, const SubdivisionGeometry &g)
            {
                const tracing::SubdivisionTemplate<N> local = tracing::makeSubdivisionTemplate<N>(g.k);
                coxeter::LatticeMap<N> map{};
                std::copy(g.matrix.begin(), g.matrix.end(), map.matrix);
                std::copy(g.inverse.begin(), g.inverse.end(), map.inverse);
                std::copy(g.offset.begin(), g.offset.end(), map.offset);
                in_.map = map;
                in_.bounds = tracing::BoundsTest<N>::make(ArrayView{g.lower.data()}, ArrayView{g.upper.data()},
                                                          tracing::coarsenMap<N>(map, g.k));
                in_.k = g.k;
                points_ = detail::DeviceBuffer<coxeter::Vertex<N>>(local.points.size());
                points_.upload(local.points.data(), local.points.size());
                edges_ = detail::DeviceBuffer<typename tracing::SubdivisionTemplate<N>::LocalEdge>(local.edges.size());
                edges_.upload(local.edges.data(), local.edges.size());
                in_.points = points_.data();
                in_.pointCount = static_cast<int>(local.points.size());
                in_.edges = edges_.data();
                in_.edgeCount = static_cast<int>(local.edges.size());
                const auto rows = static_cast<std::size_t>(manifold::centreCount(function));
                supportVectors_ = detail::DeviceBuffer<double>(rows * N);
                coefficients_ = detail::DeviceBuffer<double>(rows);
                if (rows > 0)
                {
                    supportVectors_.upload(function.supportVectors, rows * N);
                    coefficients_.upload(function.coefficients, rows);
                }
                in_.function = function;
                in_.function.supportVectors = supportVectors_.data();
                in_.function.coefficients = coefficients_.data();
                // The values of one simplex live in shared memory.
                sharedBytes_ = local.points.size() * sizeof(double);
                int device = 0, most = 0;
                OMPL_INFEAS_CUDA_CHECK(cudaGetDevice(&device));
                OMPL_INFEAS_CUDA_CHECK(cudaDeviceGetAttribute(&most, cudaDevAttrMaxSharedMemoryPerBlockOptin, device));
                if (sharedBytes_ > static_cast<std::size_t>(most))
                    throw CudaError(1, "DeviceSubdivider: the template of N = " + std::to_string(N) + ", k = " +
                                           std::to_string(g.k) + " has " + std::to_string(local.points.size()) +
                                           " points, more than one block's shared memory holds; use a smaller k");
                if (sharedBytes_ > 48 * 1024)
                    OMPL_INFEAS_CUDA_CHECK(cudaFuncSetAttribute(subdivideKernel<N>,
                                                                cudaFuncAttributeMaxDynamicSharedMemorySize,
                                                                static_cast<int>(sharedBytes_)));
                OMPL_INFEAS_CUDA_CHECK(detail::deviceMalloc(reinterpret_cast<void **>(&counter_), sizeof(unsigned long long)));
                OMPL_INFEAS_CUDA_CHECK(detail::deviceMalloc(reinterpret_cast<void **>(&keyOverflow_), sizeof(int)));
            }

            ~SubdividerN() override
            {
                (void)cudaFree(counter_);
                (void)cudaFree(keyOverflow_);
            }

            void subdivide(const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                           tracing::FineCrossingBatch &out) override
            {
                launches = 0;
                milliseconds = 0.0;
                std::vector<Found> found;
                std::vector<double> points;
                std::size_t done = 0;
                std::size_t piece = std::max<std::size_t>(1, std::min(count, pieceLimit()));
                while (done < count)
                {
                    const std::size_t n = std::min(piece, count - done);
                    std::size_t crossings = 0;
                    try
                    {
                        crossings = launchPiece(bases + done * N, orders + done * N, n, done, found, points);
                    }
                    catch (const CudaError &e)
                    {
                        if (!e.outOfMemory() || n == 1)
                            throw;
                        piece = std::max<std::size_t>(1, n / 2);  // a smaller launch, then again
                        continue;
                    }
                    perSimplex_ = std::max(perSimplex_, 1.25 * static_cast<double>(crossings) / static_cast<double>(n));
                    done += n;
                    piece = std::max<std::size_t>(1, std::min(piece, pieceLimit()));
                }
                // The CPU's order: by simplex, then by template edge.
                std::vector<std::size_t> index(found.size());
                std::iota(index.begin(), index.end(), std::size_t{0});
                std::sort(index.begin(), index.end(),
                          [&found](std::size_t a, std::size_t b) { return found[a].order < found[b].order; });
                out.keys.resize(found.size());
                out.flags.resize(found.size());
                if (checker != nullptr)
                    out.collides.resize(found.size());
                out.points.resize(found.size() * N);
                for (std::size_t r = 0; r < index.size(); ++r)
                {
                    const Found &f = found[index[r]];
                    out.keys[r] = f.key;
                    out.flags[r] = f.flags;
                    if (checker != nullptr)
                        out.collides[r] = f.collides;
                    std::copy(points.begin() + static_cast<std::ptrdiff_t>(index[r] * N),
                              points.begin() + static_cast<std::ptrdiff_t>((index[r] + 1) * N),
                              out.points.begin() + static_cast<std::ptrdiff_t>(r * N));
                }
                out.evaluations = count * static_cast<std::size_t>(in_.pointCount);
            }

            void uncovered(const coxeter::EdgeKey *edges, std::size_t count, const std::int32_t *processedBases,
                           const std::uint8_t *processedOrders, std::size_t processedCount,
                           std::vector<std::int32_t> &bases, std::vector<std::uint8_t> &orders) override
            {
                bases.clear();
                orders.clear();
                launches = 0;
                milliseconds = 0.0;
                if (count == 0)
                    return;
                // The processed set is one table (every edge asks it); an out-of-memory there is
                // an error. The edges are independent, so their launch splits as subdivide's does.
                detail::KeyTableStorage<double> processed;
                remember(processedBases, processedOrders, processedCount, processed);
                // A launch's buffers against the free memory and the cap, as subdivide's: an edge's
                // key, and room for a found simplex (a quarter of the edges find one, and more is
                // a rerun).
                const std::size_t perEdge = sizeof(coxeter::EdgeKey) + N * (sizeof(std::int32_t) + sizeof(std::uint8_t));
                std::size_t done = 0;
                std::size_t piece = std::clamp<std::size_t>(detail::deviceMemoryLimit(0, cap) / perEdge, 1, count);
                while (done < count)
                {
                    const std::size_t n = std::min(piece, count - done);
                    try
                    {
                        uncoveredPiece(edges + done, n, processed, bases, orders);
                    }
                    catch (const CudaError &e)
                    {
                        if (!e.outOfMemory() || n == 1)
                            throw;
                        piece = std::max<std::size_t>(1, n / 2);
                        continue;
                    }
                    done += n;
                }
            }

        private:
            // The closure test over n edges; appends what it found only once all of it is on the
            // host, so that a piece that fails leaves the results as they were.
            void uncoveredPiece(const coxeter::EdgeKey *edges, std::size_t n, detail::KeyTableStorage<double> &processed,
                                std::vector<std::int32_t> &bases, std::vector<std::uint8_t> &orders)
            {
                detail::DeviceBuffer<coxeter::EdgeKey> dEdges(n);
                dEdges.upload(edges, n);
                std::size_t capacity = n / 4 + 1024;
                for (;;)
                {
                    detail::DeviceBuffer<std::int32_t> dBases(capacity * N);
                    detail::DeviceBuffer<std::uint8_t> dOrders(capacity * N);
                    OMPL_INFEAS_CUDA_CHECK(cudaMemset(counter_, 0, sizeof(unsigned long long)));
                    OMPL_INFEAS_CUDA_CHECK(cudaMemset(keyOverflow_, 0, sizeof(int)));
                    detail::LaunchTimer timer;
                    timer.start();
                    uncoveredKernel<N><<<static_cast<unsigned>((n + kBlock - 1) / kBlock), kBlock>>>(
                        dEdges.data(), n, in_.k, processed.view(), dBases.data(), dOrders.data(), counter_, capacity,
                        keyOverflow_);
                    OMPL_INFEAS_CUDA_CHECK_LAUNCH("uncoveredKernel");
                    milliseconds += timer.stop();
                    ++launches;
                    unsigned long long total = 0;
                    OMPL_INFEAS_CUDA_CHECK(cudaMemcpy(&total, counter_, sizeof(total), cudaMemcpyDeviceToHost));
                    if (total > capacity)
                    {
                        capacity = static_cast<std::size_t>(total);  // exact: the rerun fits
                        continue;
                    }
                    const auto m = static_cast<std::size_t>(total);
                    std::vector<std::int32_t> pieceBases(m * N);
                    std::vector<std::uint8_t> pieceOrders(m * N);
                    dBases.download(pieceBases.data(), m * N);
                    dOrders.download(pieceOrders.data(), m * N);
                    bases.insert(bases.end(), pieceBases.begin(), pieceBases.end());
                    orders.insert(orders.end(), pieceOrders.begin(), pieceOrders.end());
                    return;
                }
            }

            // A set of the given coarse simplices on the device, for the closure test.
            void remember(const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                          detail::KeyTableStorage<double> &processed)
            {
                detail::makeTable(processed, detail::slotsFor(count, 1ULL << 12), false);
                if (count == 0)
                    return;
                detail::DeviceBuffer<std::int32_t> dBases(count * N);
                detail::DeviceBuffer<std::uint8_t> dOrders(count * N);
                dBases.upload(bases, count * N);
                dOrders.upload(orders, count * N);
                OMPL_INFEAS_CUDA_CHECK(cudaMemset(keyOverflow_, 0, sizeof(int)));
                rememberSimplicesKernel<N><<<static_cast<unsigned>((count + kBlock - 1) / kBlock), kBlock>>>(
                    dBases.data(), dOrders.data(), count, processed.view(), keyOverflow_);
                OMPL_INFEAS_CUDA_CHECK_LAUNCH("rememberSimplicesKernel");
                int problems = 0;
                OMPL_INFEAS_CUDA_CHECK(cudaMemcpy(&problems, keyOverflow_, sizeof(problems), cudaMemcpyDeviceToHost));
                if ((problems & 1) != 0)
                    throw std::out_of_range("DeviceSubdivider: a coarse simplex's base does not fit its " +
                                            std::to_string(N) + "-D key; use a larger lambda or smaller bounds");
                if ((problems & 2) != 0)
                    throw std::logic_error("DeviceSubdivider: the processed set filled up despite its sizing");
                processed.size = count;
            }

            struct Found
            {
                coxeter::EdgeKey key;
                unsigned long long order;
                std::uint8_t flags;
                std::uint8_t collides;
            };

            std::size_t bytesPerSimplex() const
            {
                const double output = perSimplex_ * static_cast<double>(sizeof(coxeter::EdgeKey) + N * sizeof(double) +
                                                                         sizeof(std::uint8_t) + sizeof(unsigned long long));
                return N * (sizeof(std::int32_t) + sizeof(std::uint8_t)) + static_cast<std::size_t>(output) + 1;
            }

            // Simplices per launch that fit the free memory share and the cap (a launch's
            // buffers are all it holds).
            std::size_t pieceLimit() const
            {
                return std::max<std::size_t>(1, detail::deviceMemoryLimit(0, cap) / bytesPerSimplex());
            }

            // One launch over n simplices (global index first); appends its crossings; returns
            // how many there were.
            std::size_t launchPiece(const std::int32_t *bases, const std::uint8_t *orders, std::size_t n,
                                    std::size_t first, std::vector<Found> &found, std::vector<double> &points)
            {
                detail::DeviceBuffer<std::int32_t> dBases(n * N);
                detail::DeviceBuffer<std::uint8_t> dOrders(n * N);
                dBases.upload(bases, n * N);
                dOrders.upload(orders, n * N);
                auto capacity = static_cast<std::size_t>(perSimplex_ * static_cast<double>(n)) + 16;
                for (;;)
                {
                    detail::DeviceBuffer<coxeter::EdgeKey> keys(capacity);
                    detail::DeviceBuffer<double> xs(capacity * N);
                    detail::DeviceBuffer<std::uint8_t> flags(capacity);
                    detail::DeviceBuffer<unsigned long long> order(capacity);
                    OMPL_INFEAS_CUDA_CHECK(cudaMemset(counter_, 0, sizeof(unsigned long long)));
                    OMPL_INFEAS_CUDA_CHECK(cudaMemset(keyOverflow_, 0, sizeof(int)));
                    const KernelOutput out{keys.data(), xs.data(), flags.data(), order.data(), counter_, capacity, keyOverflow_};
                    const int grid = static_cast<int>(std::min(n, kMaxGrid));
                    detail::LaunchTimer timer;
                    timer.start();
                    subdivideKernel<N><<<grid, kBlock, sharedBytes_>>>(in_, dBases.data(), dOrders.data(), n, out);
                    OMPL_INFEAS_CUDA_CHECK_LAUNCH("subdivideKernel");
                    milliseconds += timer.stop();
                    ++launches;
                    unsigned long long total = 0;
                    int overflow = 0;
                    OMPL_INFEAS_CUDA_CHECK(cudaMemcpy(&total, counter_, sizeof(total), cudaMemcpyDeviceToHost));
                    OMPL_INFEAS_CUDA_CHECK(cudaMemcpy(&overflow, keyOverflow_, sizeof(overflow), cudaMemcpyDeviceToHost));
                    if (overflow != 0)
                        throw std::out_of_range("DeviceSubdivider: a fine edge's lattice coordinates do not fit a " +
                                                std::to_string(N) + "-D edge key; use a larger lambda or smaller bounds");
                    if (total > capacity)
                    {
                        capacity = static_cast<std::size_t>(total);  // exact: the rerun fits
                        continue;
                    }
                    const auto m = static_cast<std::size_t>(total);
                    std::vector<coxeter::EdgeKey> hKeys(m);
                    std::vector<std::uint8_t> hFlags(m);
                    std::vector<unsigned long long> hOrder(m);
                    const std::size_t base = points.size();
                    points.resize(base + m * N);
                    keys.download(hKeys.data(), m);
                    flags.download(hFlags.data(), m);
                    order.download(hOrder.data(), m);
                    xs.download(points.data() + base, m * N);
                    std::vector<std::uint8_t> hCollides(m, 0);
                    if (checker != nullptr && m > 0)
                    {
                        // The fused check: the points stay on the device; a byte each comes back.
                        detail::DeviceBuffer<std::uint8_t> collides(m);
                        checker->checkUnitPointsOnDevice(xs.data(), m, checkLower.data(), checkWidth.data(),
                                                         collides.data());
                        collides.download(hCollides.data(), m);
                    }
                    const auto edgeCount = static_cast<unsigned long long>(in_.edgeCount);
                    for (std::size_t r = 0; r < m; ++r)
                        found.push_back({hKeys[r], hOrder[r] + first * edgeCount, hFlags[r], hCollides[r]});
                    return m;
                }
            }

            KernelInput<N> in_{};
            detail::DeviceBuffer<coxeter::Vertex<N>> points_;
            detail::DeviceBuffer<typename tracing::SubdivisionTemplate<N>::LocalEdge> edges_;
            detail::DeviceBuffer<double> supportVectors_, coefficients_;
            unsigned long long *counter_{nullptr};
            int *keyOverflow_{nullptr};
            std::size_t sharedBytes_{0};
            double perSimplex_{8.0};  // crossings per simplex the output is sized for
        };
    }  // namespace

    DeviceSubdivider::DeviceSubdivider(const manifold::RbfView &function, const SubdivisionGeometry &geometry,
                                       int device)
    {
        const int n = geometry.dimension;
        const auto nn = static_cast<std::size_t>(n);
        if (function.dimension != n || geometry.matrix.size() != nn * nn || geometry.inverse.size() != nn * nn ||
            geometry.offset.size() != nn || geometry.lower.size() != nn || geometry.upper.size() != nn ||
            geometry.k < 1)
            throw std::invalid_argument("DeviceSubdivider: the function has dimension " +
                                        std::to_string(function.dimension) + ", the geometry " + std::to_string(n) +
                                        " with k = " + std::to_string(geometry.k) +
                                        "; expected equal dimensions, N x N matrices and k >= 1");
        detail::selectDevice(device, "DeviceSubdivider");
        impl_ = coxeter::dispatchDimension(n, [&](auto d) -> std::unique_ptr<Impl> {
            constexpr int N = decltype(d)::value;
            return std::make_unique<SubdividerN<N>>(function, geometry);
        });
        impl_->dimension = n;
        impl_->device = device;
    }

    DeviceSubdivider::~DeviceSubdivider()
    {
        detail::releaseOnDevice(impl_ != nullptr ? impl_->device : 0, impl_);
    }

    void DeviceSubdivider::subdivide(const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                                     tracing::FineCrossingBatch &out)
    {
        out = tracing::FineCrossingBatch{};
        if (count == 0)
            return;
        detail::DeviceScope scope(impl_->device);
        impl_->subdivide(bases, orders, count, out);
    }

    void DeviceSubdivider::uncovered(const coxeter::EdgeKey *edges, std::size_t count,
                                     const std::int32_t *processedBases, const std::uint8_t *processedOrders,
                                     std::size_t processedCount, std::vector<std::int32_t> &bases,
                                     std::vector<std::uint8_t> &orders)
    {
        detail::DeviceScope scope(impl_->device);
        impl_->uncovered(edges, count, processedBases, processedOrders, processedCount, bases, orders);
    }

    void DeviceSubdivider::checkPointsWith(DeviceCollisionChecker *checker, const double *lower, const double *width)
    {
        if (checker != nullptr && checker->dimension() != impl_->dimension)
            throw std::invalid_argument("DeviceSubdivider::checkPointsWith: the checker's scene has " +
                                        std::to_string(checker->dimension()) + " joints, the subdivision " +
                                        std::to_string(impl_->dimension) + " dimensions");
        if (checker != nullptr && checker->device() != impl_->device)
            throw std::invalid_argument("DeviceSubdivider::checkPointsWith: the checker is on device " +
                                        std::to_string(checker->device()) + ", the subdivider on device " +
                                        std::to_string(impl_->device) + "; the fused check needs one device");
        impl_->checker = checker;
        impl_->checkLower.clear();
        impl_->checkWidth.clear();
        if (checker == nullptr)
            return;
        const auto n = static_cast<std::size_t>(checker->dimension());
        impl_->checkLower.assign(lower, lower + n);
        impl_->checkWidth.assign(width, width + n);
    }

    void DeviceSubdivider::setMemoryCap(std::size_t bytes)
    {
        impl_->cap = bytes;
    }

    int DeviceSubdivider::device() const
    {
        return impl_->device;
    }

    std::size_t DeviceSubdivider::lastLaunches() const
    {
        return impl_->launches;
    }

    double DeviceSubdivider::lastKernelMilliseconds() const
    {
        return impl_->milliseconds;
    }
}  // namespace ompl_infeas::cuda
