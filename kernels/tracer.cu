// Manifold tracing on the device (cuda/tracer.h): thin kernels over the shared coface queries,
// crossing rule, refinement and function code; the host side sizes the pieces, grows the tables
// and restores the CPU tracer's order. No Eigen here: tracer.cpp converts the request.
#include "device_trace.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "batched_launch.h"
#include "cuda_check.h"
#include "device_buffer.h"
#include "device_key_table.cuh"
#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/cuda/cuda_error.h"
#include "ompl_infeas/coxeter/edge_key_check.h"
#include "ompl_infeas/coxeter/lattice_map.h"
#include "ompl_infeas/coxeter/queries.h"
#include "ompl_infeas/tracing/bounds_test.h"
#include "ompl_infeas/tracing/crossing.h"
#include "ompl_infeas/tracing/refine_crossing.h"
#include "ompl_infeas/tracing/sort_by_key.h"

namespace ompl_infeas::cuda
{
    namespace
    {
        using coxeter::Edge;
        using coxeter::EdgeKey;
        using coxeter::Vertex;
        using detail::KeyTableView;

        // Problem flags a kernel raises (bits of one int the host reads after each piece).
        constexpr int kKeyOverflow = 1, kTableFull = 2, kOutputFull = 4;

        template <int N>
        __device__ inline bool vertexKey(const Vertex<N> &v, EdgeKey &key)
        {
            return coxeter::packEdgeKey<N>(Edge<N>{v, 0}, key);
        }

        // Appends \e key to out when this thread put it into the tested set.
        __device__ inline void admit(const KeyTableView &tested, const EdgeKey &key, EdgeKey *out,
                                     unsigned long long *outCount, unsigned long long outCapacity, int *flags)
        {
            bool inserted = false;
            if (detail::tableInsert(tested, key, inserted) == detail::kNoSlot)
            {
                atomicOr(flags, kTableFull);
                return;
            }
            if (!inserted)
                return;
            const unsigned long long at = atomicAdd(outCount, 1ULL);
            if (at < outCapacity)
                out[at] = key;
            else
                atomicOr(flags, kOutputFull);
        }

        // The seeds' edges (from the host, possibly repeated): the untested ones, once each.
        __global__ void admitKernel(const EdgeKey *keys, unsigned long long count, KeyTableView tested, EdgeKey *out,
                                    unsigned long long *outCount, unsigned long long outCapacity, int *flags)
        {
            const unsigned long long i = static_cast<unsigned long long>(blockIdx.x) * blockDim.x + threadIdx.x;
            if (i < count)
                admit(tested, keys[i], out, outCount, outCapacity, flags);
        }

        // One thread per frontier edge: the edges of its 2-simplex cofaces not tested before.
        template <int N>
        __global__ void expandKernel(const EdgeKey *frontier, unsigned long long count, KeyTableView tested,
                                     EdgeKey *out, unsigned long long *outCount, unsigned long long outCapacity,
                                     int *flags)
        {
            const unsigned long long i = static_cast<unsigned long long>(blockIdx.x) * blockDim.x + threadIdx.x;
            if (i >= count)
                return;
            const Edge<N> e = coxeter::unpackEdgeKey<N>(frontier[i]);
            coxeter::forEachTriangleCoface<N>(e, [&](const coxeter::Simplex<N> &t) {
                coxeter::forEachEdge<N>(t, [&](const Edge<N> &side) {
                    if (side == e)
                        return;
                    EdgeKey key;
                    if (!coxeter::packEdgeKey<N>(side, key))
                    {
                        atomicOr(flags, kKeyOverflow);
                        return;
                    }
                    admit(tested, key, out, outCount, outCapacity, flags);
                });
            });
        }

        // One thread per candidate: its two vertices, queued for evaluation when new.
        template <int N>
        __global__ void vertexKernel(const EdgeKey *candidates, unsigned long long count, KeyTableView vertices,
                                     unsigned long long *slots, unsigned long long *slotCount, int *flags)
        {
            const unsigned long long i = static_cast<unsigned long long>(blockIdx.x) * blockDim.x + threadIdx.x;
            if (i >= count)
                return;
            const Edge<N> e = coxeter::unpackEdgeKey<N>(candidates[i]);
            const Vertex<N> ends[2] = {e.base, coxeter::edgeEnd<N>(e)};
            for (const Vertex<N> &v : ends)
            {
                EdgeKey key;
                if (!vertexKey<N>(v, key))
                {
                    atomicOr(flags, kKeyOverflow);
                    continue;
                }
                bool inserted = false;
                const unsigned long long slot = detail::tableInsert(vertices, key, inserted);
                if (slot == detail::kNoSlot)
                    atomicOr(flags, kTableFull);
                else if (inserted)
                    slots[atomicAdd(slotCount, 1ULL)] = slot;
            }
        }

        // M at each queued vertex, into its slot's value. The queue's length is read on the device
        // (the grid covers its bound): the vertex stage, this one and the crossing test then run
        // without a read back between them.
        template <int N, class Function>
        __global__ void evaluateKernel(coxeter::LatticeMap<N> map, Function function, KeyTableView vertices,
                                       double *values, const unsigned long long *slots, const unsigned long long *count)
        {
            const unsigned long long i = static_cast<unsigned long long>(blockIdx.x) * blockDim.x + threadIdx.x;
            if (i >= *count)
                return;
            const unsigned long long slot = slots[i];
            double x[N];
            coxeter::cartesian<N>(map, coxeter::unpackEdgeKey<N>(vertices.keys[slot]).base, x);
            values[slot] = manifold::evaluate(function, x);
        }

        template <int N, class Function>
        struct TestInput
        {
            coxeter::LatticeMap<N> map;
            tracing::BoundsTest<N> bounds;
            Function function;
            bool refine;
            double refineTolerance;
            int refineIterations;
        };

        /// One crossing as the host reads it back: the edge, its point, and its bounds flags
        /// (1: reaches outside the bounds, 2: beyond the margin). One record array is one copy
        /// back a piece, where three arrays were three.
        template <int N>
        struct CrossingRecord
        {
            EdgeKey key;
            double point[N];
            unsigned flags;
        };

        // One thread per candidate: the crossing rule, the point, the bounds flags.
        template <int N, class Function>
        __global__ void testKernel(TestInput<N, Function> in, const EdgeKey *candidates, unsigned long long count,
                                   KeyTableView vertices, const double *values, CrossingRecord<N> *out,
                                   unsigned long long *outCount, int *flags)
        {
            const unsigned long long i = static_cast<unsigned long long>(blockIdx.x) * blockDim.x + threadIdx.x;
            if (i >= count)
                return;
            const Edge<N> e = coxeter::unpackEdgeKey<N>(candidates[i]);
            const Vertex<N> w = coxeter::edgeEnd<N>(e);
            EdgeKey k0, k1;
            if (!vertexKey<N>(e.base, k0) || !vertexKey<N>(w, k1))
                return;  // flagged by vertexKernel
            const unsigned long long s0 = detail::tableFind(vertices, k0), s1 = detail::tableFind(vertices, k1);
            if (s0 == detail::kNoSlot || s1 == detail::kNoSlot)
            {
                atomicOr(flags, kTableFull);
                return;
            }
            const double f0 = values[s0], f1 = values[s1];
            if (!tracing::crosses(f0, f1))
                return;
            double x0[N], x1[N], point[N];
            coxeter::cartesian<N>(in.map, e.base, x0);
            coxeter::cartesian<N>(in.map, w, x1);
            tracing::crossingPoint<N>(x0, x1, f0, f1, point);
            if (in.refine && f0 != f1)
            {
                const Function &function = in.function;
                tracing::refineCrossing<N>([&function](const double *q) { return manifold::evaluate(function, q); },
                                           x0, f0, x1, f1, in.refineTolerance, in.refineIterations, point);
            }
            CrossingRecord<N> &record = out[atomicAdd(outCount, 1ULL)];
            record.key = candidates[i];
            for (int d = 0; d < N; ++d)
                record.point[d] = point[d];
            record.flags = (in.bounds.reachesOutside(x0, x1) ? 1u : 0u) | (in.bounds.beyondMargin(x0, x1) ? 2u : 0u);
        }

        // A stage's output counts and problem flags, in one allocation: one reset and one read
        // back a stage (the small pieces of a trace are bound by these round trips).
        struct PieceStatus
        {
            unsigned long long count;     // candidates, then crossings
            unsigned long long vertices;  // new vertices queued for evaluation
            int flags;
        };

        constexpr int kBlock = 128;
        constexpr unsigned long long kInitialSlots = 1ULL << 16;

        struct ArrayView
        {
            const double *p;
            double operator()(int i) const
            {
                return p[i];
            }
        };

        unsigned gridFor(unsigned long long count)
        {
            return static_cast<unsigned>((count + kBlock - 1) / kBlock);
        }
    }  // namespace

    /// The tables and piece buffers of a trace, kept by the DeviceTracer between its traces;
    /// they only grow, and a trace starts by emptying the tables (a memset on the device).
    struct detail::TraceScratch
    {
        KeyTableStorage<double> tested, vertices;
        DeviceBuffer<EdgeKey> parents, candidates;
        DeviceBuffer<unsigned long long> slots;
        DeviceBuffer<unsigned char> crossings;  // CrossingRecord<N> of the trace's N
        DeviceBuffer<PieceStatus> status{1};
        LaunchTimer timer;
    };

    void detail::TraceScratchDeleter::operator()(TraceScratch *scratch) const
    {
        delete scratch;
    }

    namespace
    {
        // A table kept from an earlier trace is emptied; with \e remake (the tables are over a
        // memory cap set since), or absent, it is made anew at the initial size.
        void emptyTable(detail::KeyTableStorage<double> &table, bool withValues, bool remake)
        {
            if (table.capacity == 0 || remake)
            {
                table = detail::KeyTableStorage<double>();  // free first
                detail::makeTable(table, kInitialSlots, withValues);
                return;
            }
            OMPL_INFEAS_CUDA_CHECK(cudaMemsetAsync(table.state.data(), 0, table.capacity * sizeof(unsigned)));
            table.size = 0;
        }

        template <int N, class Function>
        class DeviceTrace
        {
        public:
            DeviceTrace(detail::TracerState &impl, const Function &function, const detail::TraceRequest &request)
              : impl_(impl), function_(function), request_(request), scratch_(scratchOf(impl))
            {
                std::copy(request.matrix.begin(), request.matrix.end(), map_.matrix);
                std::copy(request.inverse.begin(), request.inverse.end(), map_.inverse);
                std::copy(request.offset.begin(), request.offset.end(), map_.offset);
                test_.map = map_;
                test_.bounds = tracing::BoundsTest<N>::make(ArrayView{request.lower.data()},
                                                            ArrayView{request.upper.data()}, map_);
                test_.function = function;
                test_.refine = request.refine;
                test_.refineTolerance = request.refineTolerance;
                test_.refineIterations = request.refineIterations;
                status_ = scratch_.status.data();
                const bool overCap = impl.cap > 0 && bytesInUse() > impl.cap;
                emptyTable(scratch_.tested, false, overCap);
                emptyTable(scratch_.vertices, true, overCap);
            }

            detail::TraceResult run()
            {
                std::vector<EdgeKey> seedEdges;
                for (std::size_t r = 0; r < request_.seedCount; ++r)
                {
                    coxeter::Simplex<N> s{};
                    if (!coxeter::locate<N>(map_, request_.seeds.data() + r * N, s))
                        continue;
                    ++result_.seedsLocated;
                    coxeter::forEachEdge<N>(s, CollectKeys{seedEdges});
                }
                std::vector<EdgeKey> frontier;
                level(seedEdges, true, frontier);
                while (!frontier.empty() && !result_.truncated)
                {
                    if (stopRequested())
                        break;
                    ++result_.levels;
                    std::vector<EdgeKey> next;
                    level(frontier, false, next);
                    frontier.swap(next);
                }
                if (!result_.truncated)
                    tracing::sortByKey(result_.edges, result_.points, N);
                return std::move(result_);
            }

        private:
            // A functor, not a lambda: nvcc compiles the shared query for host and device, and a
            // host lambda would be called from its device side.
            struct CollectKeys
            {
                std::vector<EdgeKey> &keys;
                OMPL_INFEAS_HD void operator()(const Edge<N> &e) const
                {
#if !defined(__CUDA_ARCH__)
                    keys.push_back(coxeter::packEdgeKeyOrThrow<N>(e));
#endif
                }
            };

            static detail::TraceScratch &scratchOf(detail::TracerState &impl)
            {
                if (!impl.scratch)
                    impl.scratch.reset(new detail::TraceScratch);
                return *impl.scratch;
            }

            bool stopRequested()
            {
                if (request_.shouldStop && request_.shouldStop())
                    result_.truncated = true;
                return result_.truncated;
            }

            // The edges of \e parents (seeds' edges, or a frontier whose cofaces are expanded),
            // in pieces; appends the crossings to the result and the edges to follow to \e next.
            void level(const std::vector<EdgeKey> &parents, bool seedLevel, std::vector<EdgeKey> &next)
            {
                const std::size_t perParent = seedLevel ? 1 : static_cast<std::size_t>((1 << (N + 1)) - 4);
                const std::size_t pieceKeys = impl_.pieceKeys > 0 ? impl_.pieceKeys : detail::kDefaultPieceKeys;
                const std::size_t piece = std::max<std::size_t>(1, pieceKeys / perParent);
                for (std::size_t first = 0; first < parents.size(); first += piece)
                {
                    if (stopRequested())
                        return;
                    const std::size_t count = std::min(piece, parents.size() - first);
                    runPiece(parents.data() + first, count, count * perParent, seedLevel, next);
                    if (result_.truncated)
                        return;
                }
            }

            void runPiece(const EdgeKey *parents, std::size_t count, std::size_t mostNew, bool seedLevel,
                          std::vector<EdgeKey> &next)
            {
                detail::KeyTableStorage<double> &tested = scratch_.tested, &vertices = scratch_.vertices;
                detail::LaunchTimer &timer = scratch_.timer;
                ensureRoom(tested, mostNew, "tested edges");
                detail::DeviceBuffer<EdgeKey> &dParents = atLeast(scratch_.parents, count);
                dParents.upload(parents, count);
                detail::DeviceBuffer<EdgeKey> &candidates = atLeast(scratch_.candidates, mostNew);
                resetStatus();
                timer.start();
                if (seedLevel)
                    admitKernel<<<gridFor(count), kBlock>>>(dParents.data(), count, tested.view(), candidates.data(),
                                                            &status_->count, mostNew, &status_->flags);
                else
                    expandKernel<N><<<gridFor(count), kBlock>>>(dParents.data(), count, tested.view(),
                                                               candidates.data(), &status_->count, mostNew,
                                                               &status_->flags);
                OMPL_INFEAS_CUDA_CHECK_LAUNCH("expandKernel");
                timer.mark();
                ++impl_.launches;
                const unsigned long long c = readStatus().count;
                impl_.milliseconds += timer.elapsed();
                tested.size += c;
                result_.edgesTested += c;
                if (c == 0)
                    return;

                // The new vertices, their values and the crossing test run back to back: the
                // evaluation reads its count on the device, and one read back ends the three.
                ensureRoom(vertices, 2 * c, "vertex values");
                detail::DeviceBuffer<unsigned long long> &slots = atLeast(scratch_.slots, 2 * c);
                detail::DeviceBuffer<unsigned char> &records = atLeast(scratch_.crossings, c * sizeof(Record));
                auto *out = reinterpret_cast<Record *>(records.data());
                resetStatus();
                timer.start();
                vertexKernel<N><<<gridFor(c), kBlock>>>(candidates.data(), c, vertices.view(), slots.data(),
                                                        &status_->vertices, &status_->flags);
                OMPL_INFEAS_CUDA_CHECK_LAUNCH("vertexKernel");
                evaluateKernel<N><<<gridFor(2 * c), kBlock>>>(map_, function_, vertices.view(), vertices.values.data(),
                                                              slots.data(), &status_->vertices);
                OMPL_INFEAS_CUDA_CHECK_LAUNCH("evaluateKernel");
                testKernel<N><<<gridFor(c), kBlock>>>(test_, candidates.data(), c, vertices.view(),
                                                      vertices.values.data(), out, &status_->count, &status_->flags);
                OMPL_INFEAS_CUDA_CHECK_LAUNCH("testKernel");
                timer.mark();
                impl_.launches += 3;
                const PieceStatus status = readStatus();
                impl_.milliseconds += timer.elapsed();
                vertices.size += status.vertices;
                result_.functionEvaluations += status.vertices;
                const auto x = static_cast<std::size_t>(status.count);
                std::vector<Record> found(x);
                OMPL_INFEAS_CUDA_CHECK(cudaMemcpy(found.data(), out, x * sizeof(Record), cudaMemcpyDeviceToHost));
                for (const Record &r : found)
                {
                    if (result_.edges.size() >= request_.maxEdges)
                    {
                        result_.truncated = true;
                        return;
                    }
                    result_.edges.push_back(r.key);
                    result_.points.insert(result_.points.end(), r.point, r.point + N);
                    result_.leavesBounds = result_.leavesBounds || (r.flags & 1u) != 0;
                    if ((r.flags & 2u) != 0)
                        ++result_.edgesBeyondBounds;
                    else
                        next.push_back(r.key);
                }
            }

            using Record = CrossingRecord<N>;

            // The piece buffers only grow: a cudaMalloc per piece cost more than the kernels of a
            // small piece.
            template <class T>
            static detail::DeviceBuffer<T> &atLeast(detail::DeviceBuffer<T> &buffer, std::size_t count)
            {
                if (buffer.size() < count)
                {
                    const std::size_t grown = std::max(count, 2 * buffer.size());
                    buffer = detail::DeviceBuffer<T>();  // free first: the old and new need not fit together
                    buffer = detail::DeviceBuffer<T>(grown);
                }
                return buffer;
            }

            // Asynchronous: ordered before the next launch on the default stream.
            void resetStatus()
            {
                OMPL_INFEAS_CUDA_CHECK(cudaMemsetAsync(status_, 0, sizeof(PieceStatus)));
            }

            // Waits for the stage and raises its flags as errors.
            PieceStatus readStatus()
            {
                PieceStatus status{};
                OMPL_INFEAS_CUDA_CHECK(cudaMemcpy(&status, status_, sizeof(status), cudaMemcpyDeviceToHost));
                checkFlags(status.flags);
                return status;
            }

            void checkFlags(int flags) const
            {
                if ((flags & kKeyOverflow) != 0)
                    throw std::out_of_range("DeviceTracer: a vertex's lattice coordinates do not fit a " +
                                            std::to_string(N) + "-D edge key; use a larger lambda or smaller bounds");
                // The pieces and tables are sized so that neither can happen: a bug, not an input.
                if ((flags & (kTableFull | kOutputFull)) != 0)
                    throw std::logic_error("DeviceTracer: a hash table or candidate buffer filled up despite its sizing");
            }

            std::size_t bytesInUse() const
            {
                return scratch_.tested.bytes() + scratch_.vertices.bytes();
            }

            // Doubles \e table (rehashing on the device) until \e adding more keys keep it at most
            // half full: linear probing stays short, and no insert of the next piece can fail.
            void ensureRoom(detail::KeyTableStorage<double> &table, std::size_t adding, const char *what)
            {
                const unsigned long long slots = detail::slotsForRoom(table, adding);
                if (slots == table.capacity)
                    return;
                const bool withValues = table.values.size() > 0;
                const std::size_t grownBytes = static_cast<std::size_t>(slots) *
                                               detail::KeyTableStorage<double>::bytesPerSlot(withValues);
                const std::size_t limit = detail::deviceMemoryLimit(bytesInUse(), impl_.cap);
                if (bytesInUse() + grownBytes > limit)
                    throw CudaError(2, std::string("DeviceTracer: the table of ") + what + " would need " +
                                           std::to_string(grownBytes >> 20) + " MiB more (" +
                                           std::to_string(bytesInUse() >> 20) + " MiB in use), beyond the " +
                                           std::to_string(limit >> 20) +
                                           " MiB the device memory and the cap allow; use a larger lambda or a "
                                           "smaller edge budget");
                detail::growTable(table, slots, &status_->flags);
                ++impl_.launches;
            }

            detail::TracerState &impl_;
            Function function_;
            const detail::TraceRequest &request_;
            detail::TraceScratch &scratch_;
            coxeter::LatticeMap<N> map_{};
            TestInput<N, Function> test_{};
            PieceStatus *status_{nullptr};
            detail::TraceResult result_;
        };
    }  // namespace

    detail::TraceResult detail::traceOnDevice(TracerState &state, const TraceRequest &request)
    {
        return coxeter::dispatchDimension(request.dimension, [&](auto dimension) {
            constexpr int N = decltype(dimension)::value;
            if (state.isSphere)
                return DeviceTrace<N, manifold::SphereView>(state, state.sphere, request).run();
            return DeviceTrace<N, manifold::RbfView>(state, state.rbf, request).run();
        });
    }
}  // namespace ompl_infeas::cuda
