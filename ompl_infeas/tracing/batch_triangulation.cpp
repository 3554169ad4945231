#include "ompl_infeas/tracing/batch_triangulation.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>

#include "ompl_infeas/core/key_hash.h"
#include "ompl_infeas/core/parallel_for.h"
#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/coxeter/edge_key_check.h"
#include "ompl_infeas/coxeter/locate_exact.h"
#include "ompl_infeas/coxeter/queries.h"
#include "ompl_infeas/tracing/bounds_test.h"
#include "ompl_infeas/tracing/crossing.h"
#include "ompl_infeas/tracing/fine_crossing.h"
#include "ompl_infeas/tracing/key_table.h"
#include "ompl_infeas/tracing/coarse_cover.h"
#include "ompl_infeas/tracing/sort_by_key.h"
#include "ompl_infeas/tracing/subdivision_template.h"

namespace ompl_infeas::tracing
{
    namespace
    {
        using coxeter::EdgeKey;

        template <int N>
        struct CoarseSimplexHash
        {
            std::uint64_t operator()(const CoarseSimplex<N> &c) const
            {
                std::uint64_t h = 0x2545f4914f6cdd1dULL;
                for (int i = 0; i < N; ++i)
                    h = mixKey(h ^ static_cast<std::uint32_t>(c.base.c[i]));
                std::uint64_t order = 0;
                for (int i = 0; i < N; ++i)
                    order = order << 4 | c.order[i];
                return mixKey(h ^ order);
            }
        };

        template <int N>
        struct VertexHash
        {
            std::uint64_t operator()(const coxeter::Vertex<N> &v) const
            {
                std::uint64_t h = 0x9e3779b97f4a7c15ULL;
                for (int i = 0; i < N; ++i)
                    h = mixKey(h ^ static_cast<std::uint32_t>(v.c[i]));
                return h;
            }
        };

        template <class T>
        void sortUnique(std::vector<T> &v)
        {
            std::sort(v.begin(), v.end());
            v.erase(std::unique(v.begin(), v.end()), v.end());
        }

        template <int N>
        class BatchRun
        {
        public:
            BatchRun(const manifold::ImplicitFunction &function, const coxeter::CoxeterTriangulation &fine,
                     const BoundsBox &bounds, const BatchOptions &options, std::function<bool()> shouldStop)
              : function_(function)
              , shouldStop_(std::move(shouldStop))
              , options_(options)
              , threads_(resolveThreadCount(options.threads))
              , local_(makeSubdivisionTemplate<N>(options.k))
              , map_(fine.latticeMap<N>())
              , bounds_(BoundsTest<N>::make(bounds.lower, bounds.upper, coarsenMap(map_, options.k)))
            {
            }

            void run(const TracedManifold &coarse, const Eigen::MatrixXd &seeds, BatchTriangulation &out)
            {
                out.statistics.coarseEdges = coarse.edges.size();
                out.statistics.templateEdges = local_.edges.size();
                out.fine.dimension = N;
                if (shouldStop_ && shouldStop_())
                    out.fine.truncated = true;
                // The first round streams: the N-simplex cofaces of the coarse edges, in edge
                // order, each subdivided in the batch it first appears in. A 6-D coarse trace
                // has millions of cofaces, and collecting and sorting them all first took
                // seconds the termination condition could not interrupt; streamed, the stop is
                // polled every few edges, and the order is the same for any thread count.
                std::vector<CoarseSimplex<N>> pending;
                const std::size_t batchSize = std::max<std::size_t>(1, options_.batchSize);
                auto take = [&](const coxeter::Simplex<N> &s) {
                    const CoarseSimplex<N> c = fromSimplex<N>(s);
                    if (markProcessed(c))
                        pending.push_back(c);
                };
                for (std::size_t e = 0; e < coarse.edges.size() && !out.fine.truncated; ++e)
                {
                    if ((e & 15) == 0 && stopped(out))
                        break;
                    coxeter::forEachFullCoface<N>(coxeter::unpackEdgeKey<N>(coarse.edges[e]), take);
                    if (pending.size() >= batchSize)
                    {
                        subdivide(pending, out);
                        pending.clear();
                    }
                }
                // The seeds' own coarse simplices too: a surface piece smaller than a coarse
                // simplex (a pocket around one sample) crosses no coarse edge, but a seed on it
                // names the simplex that holds it, and closure grows it from there.
                if (!out.fine.truncated)
                {
                    addSeedSimplices(seeds, take);
                    subdivide(pending, out);
                }
                std::vector<CoarseSimplex<N>> round;
                if (options_.closeSurface && !out.fine.truncated)
                {
                    round = uncovered(out.fine.edges, 0);
                    if (!round.empty())
                    {
                        ++out.statistics.closureRounds;
                        out.statistics.closureSimplices += round.size();
                    }
                }
                while (!round.empty())
                {
                    if (stopped(out))
                        break;
                    for (const CoarseSimplex<N> &c : round)
                        markProcessed(c);
                    const std::size_t firstNew = out.fine.edges.size();
                    subdivide(round, out);
                    if (out.fine.truncated)
                        break;
                    round = uncovered(out.fine.edges, firstNew);
                    if (round.empty())
                        break;
                    ++out.statistics.closureRounds;
                    out.statistics.closureSimplices += round.size();
                }
                // A stop seen anywhere may have left partial work: once the condition has fired,
                // the result is marked truncated (conditions stay true once they fire).
                if (shouldStop_ && shouldStop_())
                    out.fine.truncated = true;
                out.statistics.coarseSimplices = processed_.size();
                out.fine.statistics.functionEvaluations = evaluations_;
                // A cut-short surface is a set of points to check, not a proof: leave it in the
                // order found (sorting tens of millions of edges would delay the stop by seconds).
                if (!out.fine.truncated)
                    sortByKey(out.fine.edges, out.fine.points, N);
            }

        private:
            bool markProcessed(const CoarseSimplex<N> &c)
            {
                if (!processed_.insert(c, 1))
                    return false;
                processedList_.push_back(c);
                return true;
            }

            bool stopped(BatchTriangulation &out) const
            {
                if (shouldStop_ && shouldStop_())
                    out.fine.truncated = true;
                return out.fine.truncated;
            }

            template <class Take>
            void addSeedSimplices(const Eigen::MatrixXd &seeds, Take &take) const
            {
                const coxeter::LatticeMap<N> coarse = coarsenMap(map_, options_.k);
                for (Eigen::Index r = 0; r < seeds.rows(); ++r)
                {
                    double p[N];
                    bool inside = true;
                    for (int i = 0; i < N; ++i)
                    {
                        p[i] = seeds(r, i);
                        inside = inside && p[i] >= bounds_.lower[i] && p[i] <= bounds_.upper[i];
                    }
                    coxeter::Simplex<N> located{};
                    if (!inside || !coxeter::locate<N>(coarse, p, located))
                        continue;
                    coxeter::forEachFullCoface<N>(located, take);
                }
            }

            // Subdivides the simplices batch by batch; appends the new fine crossings to out.
            void subdivide(const std::vector<CoarseSimplex<N>> &simplices, BatchTriangulation &out)
            {
                const std::size_t batchSize = std::max<std::size_t>(1, options_.batchSize);
                for (std::size_t first = 0; first < simplices.size(); first += batchSize)
                {
                    if (stopped(out))
                        return;
                    const std::size_t last = std::min(simplices.size(), first + batchSize);
                    ++out.statistics.batches;
                    if (options_.subdivideBatch)
                    {
                        if (keepDeviceCrossings(simplices, first, last, out))
                            return;
                        continue;
                    }
                    if (!evaluateVertices(simplices, first, last))
                    {
                        out.fine.truncated = true;
                        return;
                    }
                    std::vector<std::vector<FineCrossing<N>>> found(threads_);
                    // A coarse simplex is a lot of work (every template edge tested): small grain.
                    parallelFor(
                        last - first, threads_,
                        [&](std::size_t begin, std::size_t end, std::size_t slice) {
                            subdivideSlice(simplices, first + begin, first + end, found[slice]);
                        },
                        4);
                    out.statistics.fineEdgesTested += (last - first) * local_.edges.size();
                    const std::size_t before = out.fine.edges.size();
                    for (const auto &slice : found)
                        for (const FineCrossing<N> &x : slice)
                            keep(x.key, x.point, x.outsideBox, x.beyondMargin, out);
                    if (handBack(before, nullptr, out))
                        return;
                }
                out.fine.statistics.edgesTested = out.statistics.fineEdgesTested;
            }

            // Keeps a crossing unless an earlier one had its key: edges on faces shared by two
            // coarse simplices come twice, with equal points. True when kept.
            bool keep(const EdgeKey &key, const double *point, bool outsideBox, bool beyondMargin,
                      BatchTriangulation &out)
            {
                if (!kept_.insert(key, 1))
                    return false;
                followed_.push_back(beyondMargin ? 0 : 1);
                out.fine.edges.push_back(key);
                out.fine.points.insert(out.fine.points.end(), point, point + N);
                out.fine.leavesBounds = out.fine.leavesBounds || outsideBox;
                if (beyondMargin)
                    ++out.fine.statistics.edgesBeyondBounds;
                return true;
            }

            // Hands the crossings kept from index \e before on (with their verdicts, if any) to
            // afterBatch; true when it ends the run.
            bool handBack(std::size_t before, const std::uint8_t *collides, BatchTriangulation &out)
            {
                const std::size_t added = out.fine.edges.size() - before;
                if (!options_.afterBatch || added == 0 ||
                    !options_.afterBatch(out.fine.points.data() + before * N, added, collides))
                    return false;
                out.stoppedEarly = true;
                out.fine.truncated = true;
                return true;
            }

            // The device's crossings of simplices [first, last), kept as the CPU's are; true when
            // afterBatch ended the run.
            bool keepDeviceCrossings(const std::vector<CoarseSimplex<N>> &simplices, std::size_t first,
                                     std::size_t last, BatchTriangulation &out)
            {
                const std::size_t count = last - first;
                std::vector<std::int32_t> bases(count * N);
                std::vector<std::uint8_t> orders(count * N);
                for (std::size_t s = 0; s < count; ++s)
                    for (int i = 0; i < N; ++i)
                    {
                        bases[s * N + i] = simplices[first + s].base.c[i];
                        orders[s * N + i] = simplices[first + s].order[i];
                    }
                FineCrossingBatch batch;
                options_.subdivideBatch(bases.data(), orders.data(), count, batch);
                evaluations_ += batch.evaluations;
                out.statistics.fineEdgesTested += count * local_.edges.size();
                const std::size_t before = out.fine.edges.size();
                const bool checked = batch.collides.size() == batch.keys.size() && !batch.keys.empty();
                std::vector<std::uint8_t> collides;
                for (std::size_t x = 0; x < batch.keys.size(); ++x)
                    if (keep(batch.keys[x], batch.points.data() + x * N, (batch.flags[x] & 1u) != 0,
                             (batch.flags[x] & 2u) != 0, out) &&
                        checked)
                        collides.push_back(batch.collides[x]);
                out.fine.statistics.edgesTested = out.statistics.fineEdgesTested;
                return handBack(before, checked ? collides.data() : nullptr, out);
            }

            // M at every fine vertex of the batch's simplices, into the cache. Almost every
            // template point lies on the boundary of its coarse simplex (all of them for k <= N),
            // so neighbouring simplices share most vertices: each is evaluated once per run.
            bool evaluateVertices(const std::vector<CoarseSimplex<N>> &simplices, std::size_t first, std::size_t last)
            {
                const std::size_t points = local_.points.size();
                std::vector<coxeter::Vertex<N>> missing;
                KeyTable<std::uint8_t, coxeter::Vertex<N>, VertexHash<N>> queued(points * (last - first) / 4 + 16);
                for (std::size_t s = first; s < last; ++s)
                    for (std::size_t p = 0; p < points; ++p)
                    {
                        const coxeter::Vertex<N> v = toFine<N>(local_.points[p], simplices[s].base, simplices[s].order, local_.k);
                        if (values_.find(v) == nullptr && queued.insert(v, 1))
                            missing.push_back(v);
                    }
                std::vector<double> values(missing.size());
                if (!(options_.evaluateValues ? evaluateAtOnce(missing, values) : evaluateOnThreads(missing, values)))
                    return false;  // values missing: the caller sees the stop and ends the run
                for (std::size_t i = 0; i < missing.size(); ++i)
                    values_.insert(missing[i], values[i]);
                evaluations_ += missing.size();
                return true;
            }

            // One call for the whole batch: a device evaluator wants many points at once.
            bool evaluateAtOnce(const std::vector<coxeter::Vertex<N>> &missing, std::vector<double> &values) const
            {
                if (shouldStop_ && shouldStop_())
                    return false;
                std::vector<double> coordinates(missing.size() * N);
                parallelFor(
                    missing.size(), threads_,
                    [&](std::size_t begin, std::size_t end, std::size_t) {
                        for (std::size_t i = begin; i < end; ++i)
                            coxeter::cartesian<N>(map_, missing[i], coordinates.data() + i * N);
                    },
                    1024);
                options_.evaluateValues(coordinates.data(), missing.size(), values.data());
                return true;
            }

            // The function's own values() on the worker threads, 256 points at a time, polling.
            bool evaluateOnThreads(const std::vector<coxeter::Vertex<N>> &missing, std::vector<double> &values) const
            {
                std::atomic<bool> stopped{false};
                parallelFor(
                    missing.size(), threads_,
                    [&](std::size_t begin, std::size_t end, std::size_t) {
                        std::vector<double> coordinates(256 * N);
                        for (std::size_t piece = begin; piece < end; piece += 256)
                        {
                            if (stopped || (shouldStop_ && shouldStop_()))
                            {
                                stopped = true;
                                return;
                            }
                            const std::size_t last = std::min(end, piece + 256);
                            for (std::size_t i = piece; i < last; ++i)
                                coxeter::cartesian<N>(map_, missing[i], coordinates.data() + (i - piece) * N);
                            function_.values(coordinates.data(), last - piece, values.data() + piece);
                        }
                    },
                    256);
                return !stopped;
            }

            void subdivideSlice(const std::vector<CoarseSimplex<N>> &simplices, std::size_t begin, std::size_t end,
                                std::vector<FineCrossing<N>> &found) const
            {
                const std::size_t points = local_.points.size();
                std::vector<double> values(points);
                std::vector<coxeter::Vertex<N>> vertices(points);
                for (std::size_t s = begin; s < end; ++s)
                {
                    if (((s - begin) & 15) == 0 && shouldStop_ && shouldStop_())
                        return;  // the batch loop sees the stop and marks the result truncated
                    const CoarseSimplex<N> &c = simplices[s];
                    for (std::size_t p = 0; p < points; ++p)
                    {
                        vertices[p] = toFine<N>(local_.points[p], c.base, c.order, local_.k);
                        values[p] = *values_.find(vertices[p]);  // filled by evaluateVertices
                    }
                    for (const auto &e : local_.edges)
                    {
                        const double f0 = values[e.from], f1 = values[e.to];
                        if (!crosses(f0, f1))
                            continue;
                        FineCrossing<N> x{};
                        const coxeter::Edge<N> edge{vertices[e.from], toFineMask<N>(e.mask, c.order)};
                        if (!fineCrossing<N>(map_, bounds_, vertices[e.from], vertices[e.to], edge.mask, f0, f1, x))
                            coxeter::packEdgeKeyOrThrow<N>(edge);  // names the coordinate out of range
                        found.push_back(x);
                    }
                }
            }

            // The coarse simplices, not yet subdivided, that hold a fine 2-simplex coface of one
            // of the fine edges from index firstNew on (sorted, distinct).
            std::vector<CoarseSimplex<N>> uncovered(const std::vector<EdgeKey> &edges, std::size_t firstNew) const
            {
                if (options_.uncoveredBatch)
                    return uncoveredElsewhere(edges, firstNew);
                std::vector<std::vector<CoarseSimplex<N>>> found(threads_);
                parallelFor(edges.size() - firstNew, threads_, [&](std::size_t begin, std::size_t end, std::size_t slice) {
                    for (std::size_t i = firstNew + begin; i < firstNew + end; ++i)
                    {
                        // Every edge: in 6-D one edge's triangle cofaces and their full cofaces
                        // are thousands of lookups, and 256 edges between polls took 0.3-0.8 s.
                        if (shouldStop_ && shouldStop_())
                            return;  // the next round's check marks the result truncated
                        if (followed_[i] == 0)  // beyond the bounds margin: not followed
                            continue;
                        const coxeter::Edge<N> e = coxeter::unpackEdgeKey<N>(edges[i]);
                        forEachUncoveredCoface<N>(
                            e, local_.k, [&](const CoarseSimplex<N> &c) { return processed_.find(c) != nullptr; },
                            [&](const CoarseSimplex<N> &c) { found[slice].push_back(c); });
                    }
                });
                std::vector<CoarseSimplex<N>> all;
                for (auto &f : found)
                    all.insert(all.end(), f.begin(), f.end());
                sortUnique(all);
                return all;
            }

            // The closure test through BatchOptions::uncoveredBatch (the device's).
            std::vector<CoarseSimplex<N>> uncoveredElsewhere(const std::vector<EdgeKey> &edges, std::size_t firstNew) const
            {
                std::vector<EdgeKey> followed;
                for (std::size_t i = firstNew; i < edges.size(); ++i)
                    if (followed_[i] != 0)  // beyond the bounds margin: not followed
                        followed.push_back(edges[i]);
                std::vector<std::int32_t> processedBases(processedList_.size() * N);
                std::vector<std::uint8_t> processedOrders(processedList_.size() * N);
                for (std::size_t s = 0; s < processedList_.size(); ++s)
                    for (int i = 0; i < N; ++i)
                    {
                        processedBases[s * N + i] = processedList_[s].base.c[i];
                        processedOrders[s * N + i] = processedList_[s].order[i];
                    }
                std::vector<std::int32_t> bases;
                std::vector<std::uint8_t> orders;
                options_.uncoveredBatch(followed.data(), followed.size(), processedBases.data(), processedOrders.data(),
                                        processedList_.size(), bases, orders);
                std::vector<CoarseSimplex<N>> all(bases.size() / N);
                for (std::size_t s = 0; s < all.size(); ++s)
                    for (int i = 0; i < N; ++i)
                    {
                        all[s].base.c[i] = bases[s * N + i];
                        all[s].order[i] = orders[s * N + i];
                    }
                sortUnique(all);
                return all;
            }

            const manifold::ImplicitFunction &function_;
            std::function<bool()> shouldStop_;
            BatchOptions options_;
            unsigned threads_;
            SubdivisionTemplate<N> local_;
            coxeter::LatticeMap<N> map_;
            BoundsTest<N> bounds_;
            KeyTable<std::uint8_t, CoarseSimplex<N>, CoarseSimplexHash<N>> processed_;
            KeyTable<std::uint8_t> kept_;  // fine edges found
            std::vector<std::uint8_t> followed_;  // per kept fine edge, in order: 0 when beyond the margin
            std::vector<CoarseSimplex<N>> processedList_;  // processed_'s simplices, in insertion order
            KeyTable<double, coxeter::Vertex<N>, VertexHash<N>> values_;  // M at fine vertices
            std::size_t evaluations_{0};
        };

        template <int N>
        BatchTriangulation run(const manifold::ImplicitFunction &function, const coxeter::CoxeterTriangulation &fine,
                               const Eigen::MatrixXd &seeds, const BoundsBox &bounds, const TracingOptions &tracing,
                               const BatchOptions &options)
        {
            const auto start = std::chrono::steady_clock::now();
            BatchRun<N> batch(function, fine, bounds, options, tracing.shouldStop);
            const coxeter::CoxeterTriangulation coarseTriangulation(fine.matrix() * static_cast<double>(options.k),
                                                                    fine.offset());
            BatchTriangulation out;
            out.coarse = traceManifold(function, coarseTriangulation, seeds, bounds, tracing);
            out.fine.statistics.seeds = out.coarse.statistics.seeds;
            out.fine.statistics.seedsLocated = out.coarse.statistics.seedsLocated;
            out.fine.truncated = out.coarse.truncated;
            batch.run(out.coarse, seeds, out);
            out.statistics.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            out.fine.statistics.seconds = out.statistics.seconds;
            return out;
        }
    }  // namespace

    BatchTriangulation batchTriangulate(const manifold::ImplicitFunction &function,
                                        const coxeter::CoxeterTriangulation &fineTriangulation,
                                        const Eigen::MatrixXd &seeds, const BoundsBox &bounds,
                                        const TracingOptions &tracing, const BatchOptions &batch)
    {
        if (batch.k < 1)
            throw std::invalid_argument("batchTriangulate: k is " + std::to_string(batch.k) +
                                        "; expected a positive subdivision factor");
        return coxeter::dispatchDimension(fineTriangulation.dimension(), [&](auto n) {
            constexpr int N = decltype(n)::value;
            return run<N>(function, fineTriangulation, seeds, bounds, tracing, batch);
        });
    }
}  // namespace ompl_infeas::tracing
