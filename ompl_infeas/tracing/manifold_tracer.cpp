#include "ompl_infeas/tracing/manifold_tracer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "ompl_infeas/core/parallel_for.h"
#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/coxeter/edge_key_check.h"
#include "ompl_infeas/coxeter/lattice_map.h"
#include "ompl_infeas/coxeter/queries.h"
#include "ompl_infeas/tracing/bounds_test.h"
#include "ompl_infeas/tracing/crossing.h"
#include "ompl_infeas/tracing/key_table.h"
#include "ompl_infeas/tracing/refine_crossing.h"
#include "ompl_infeas/tracing/sort_by_key.h"

namespace ompl_infeas::tracing
{
    namespace
    {
        using coxeter::Edge;
        using coxeter::EdgeKey;
        using coxeter::Simplex;
        using coxeter::Vertex;

        template <int N>
        EdgeKey vertexKey(const Vertex<N> &v)
        {
            return coxeter::packEdgeKeyOrThrow<N>(Edge<N>{v, 0});
        }

        // The distinct keys of all \e parts, into \e out. A BFS level can hold tens of millions
        // of candidates, and one sort, one hash table or even one concatenation of all of them
        // took over a second with no chance to stop; so each part is split by hash into buckets
        // (in parallel), then each bucket is gathered, sorted and deduplicated on its own,
        // polling \e stop throughout. The result is ordered by bucket, then key: the same for
        // any thread count. Returns false, leaving \e out unspecified, if stopped.
        bool dedupe(std::vector<std::vector<EdgeKey>> &parts, std::vector<EdgeKey> &out, unsigned threads,
                    const std::function<bool()> &stop)
        {
            constexpr std::size_t buckets = 256, pollEvery = std::size_t{1} << 16;
            std::atomic<bool> stopped{false};
            auto halt = [&] {
                if (!stopped && stop && stop())
                    stopped = true;
                return stopped.load();
            };
            std::vector<std::vector<std::vector<EdgeKey>>> split(parts.size(), std::vector<std::vector<EdgeKey>>(buckets));
            parallelFor(
                parts.size(), threads,
                [&](std::size_t begin, std::size_t end, std::size_t) {
                    for (std::size_t p = begin; p < end; ++p)
                    {
                        for (std::size_t i = 0; i < parts[p].size(); ++i)
                        {
                            if ((i & (pollEvery - 1)) == 0 && halt())
                                return;
                            split[p][coxeter::hashEdgeKey(parts[p][i]) >> 56].push_back(parts[p][i]);
                        }
                        std::vector<EdgeKey>().swap(parts[p]);
                    }
                },
                1);
            if (stopped)
                return false;
            std::vector<std::vector<EdgeKey>> bucket(buckets);
            parallelFor(
                buckets, threads,
                [&](std::size_t begin, std::size_t end, std::size_t) {
                    for (std::size_t b = begin; b < end; ++b)
                    {
                        if (halt())
                            return;
                        for (auto &part : split)
                        {
                            bucket[b].insert(bucket[b].end(), part[b].begin(), part[b].end());
                            std::vector<EdgeKey>().swap(part[b]);
                        }
                        std::sort(bucket[b].begin(), bucket[b].end());
                        bucket[b].erase(std::unique(bucket[b].begin(), bucket[b].end()), bucket[b].end());
                    }
                },
                1);
            if (stopped)
                return false;
            std::size_t total = 0;
            for (const auto &b : bucket)
                total += b.size();
            out.clear();
            out.reserve(total);
            for (const auto &b : bucket)
                out.insert(out.end(), b.begin(), b.end());
            return true;
        }

        /// One intersecting edge found while testing a level.
        template <int N>
        struct Crossing
        {
            std::size_t candidate;
            double point[N];
            bool outsideBox;     // an endpoint outside the bounds
            bool beyondMargin;   // both endpoints more than one simplex outside
        };

        template <int N>
        class Tracer
        {
        public:
            Tracer(const manifold::ImplicitFunction &function, const coxeter::CoxeterTriangulation &triangulation,
                   const BoundsBox &bounds, const TracingOptions &options)
              : function_(function)
              , map_(triangulation.latticeMap<N>())
              , options_(options)
              , threads_(resolveThreadCount(options.threads))
              , bounds_(BoundsTest<N>::make(bounds.lower, bounds.upper, map_))
            {
            }

            TracedManifold run(const Eigen::MatrixXd &seeds)
            {
                const auto start = std::chrono::steady_clock::now();
                result_.dimension = N;
                result_.statistics.seeds = static_cast<std::size_t>(seeds.rows());
                std::vector<EdgeKey> candidates;
                for (Eigen::Index r = 0; r < seeds.rows(); ++r)
                {
                    double p[N];
                    for (int i = 0; i < N; ++i)
                        p[i] = seeds(r, i);
                    Simplex<N> s{};
                    if (!coxeter::locate<N>(map_, p, s))
                        continue;
                    ++result_.statistics.seedsLocated;
                    coxeter::forEachEdge<N>(s, [&](const Edge<N> &e) {
                        const EdgeKey k = coxeter::packEdgeKeyOrThrow<N>(e);
                        if (tested_.find(k) == nullptr)
                            candidates.push_back(k);
                    });
                }
                std::vector<std::vector<EdgeKey>> initial{std::move(candidates)};
                std::vector<EdgeKey> frontier = test(initial);
                while (!frontier.empty() && !result_.truncated)
                {
                    if (options_.shouldStop && options_.shouldStop())
                    {
                        result_.truncated = true;
                        break;
                    }
                    ++result_.statistics.levels;
                    std::vector<std::vector<EdgeKey>> next = expand(frontier);
                    frontier = test(next);
                }
                result_.truncated = result_.truncated || stopped_;
                if (!result_.truncated)  // a cut-short trace is discarded: do not spend time sorting it
                    sortByKey(result_.edges, result_.points, N);
                result_.statistics.seconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                return std::move(result_);
            }

        private:
            // Polled every few hundred items inside the parallel stages, so that a termination
            // condition cuts even a single huge BFS level short.
            bool stopRequested(std::size_t item) const
            {
                if ((item & 255) != 0 || !options_.shouldStop || !options_.shouldStop())
                    return false;
                stopped_ = true;
                return true;
            }

            // The untested edges of the 2-simplex cofaces of the frontier, possibly repeated.
            std::vector<std::vector<EdgeKey>> expand(const std::vector<EdgeKey> &frontier) const
            {
                std::vector<std::vector<EdgeKey>> found(threads_);
                parallelFor(frontier.size(), threads_, [&](std::size_t begin, std::size_t end, std::size_t slice) {
                    std::vector<EdgeKey> &out = found[slice];
                    for (std::size_t f = begin; f < end && !stopRequested(f - begin); ++f)
                    {
                        const Edge<N> e = coxeter::unpackEdgeKey<N>(frontier[f]);
                        coxeter::forEachTriangleCoface<N>(e, [&](const Simplex<N> &t) {
                            coxeter::forEachEdge<N>(t, [&](const Edge<N> &side) {
                                if (side == e)
                                    return;
                                const EdgeKey k = coxeter::packEdgeKeyOrThrow<N>(side);
                                if (tested_.find(k) == nullptr)
                                    out.push_back(k);
                            });
                        });
                    }
                });
                return found;
            }

            // Evaluates M once at each vertex of the candidates that has no cached value.
            void evaluateVertices(const std::vector<EdgeKey> &candidates)
            {
                std::vector<std::vector<EdgeKey>> missing(threads_);
                parallelFor(candidates.size(), threads_, [&](std::size_t begin, std::size_t end, std::size_t slice) {
                    for (std::size_t c = begin; c < end && !stopRequested(c - begin); ++c)
                    {
                        const Edge<N> e = coxeter::unpackEdgeKey<N>(candidates[c]);
                        for (const Vertex<N> &v : {e.base, coxeter::edgeEnd<N>(e)})
                        {
                            const EdgeKey k = vertexKey<N>(v);
                            if (vertexValues_.find(k) == nullptr)
                                missing[slice].push_back(k);
                        }
                    }
                });
                std::vector<EdgeKey> vertices;
                if (stopped_ || !dedupe(missing, vertices, threads_, options_.shouldStop))
                {
                    stopped_ = true;
                    return;
                }
                std::vector<double> values(vertices.size());
                // In pieces, polling the stop: one level's vertices of a many-centre RBF took
                // seconds, past a planner's termination condition.
                parallelFor(vertices.size(), threads_, [&](std::size_t begin, std::size_t end, std::size_t) {
                    std::vector<double> coordinates(256 * N);
                    for (std::size_t piece = begin; piece < end; piece += 256)
                    {
                        if (stopRequested(0))
                            return;
                        const std::size_t last = std::min(end, piece + 256);
                        for (std::size_t k = piece; k < last; ++k)
                            coxeter::cartesian<N>(map_, coxeter::unpackEdgeKey<N>(vertices[k]).base,
                                                  coordinates.data() + (k - piece) * N);
                        function_.values(coordinates.data(), last - piece, values.data() + piece);
                    }
                });
                if (stopped_)
                    return;  // some values were never computed: cache none of them
                vertexValues_.reserve(vertexValues_.size() + vertices.size());
                for (std::size_t k = 0; k < vertices.size(); ++k)
                    vertexValues_.insert(vertices[k], values[k]);
                result_.statistics.functionEvaluations += vertices.size();
            }

            void refine(const double *x0, double f0, const double *x1, double f1, double *point) const
            {
                auto valueAt = [this](const double *q) {
                    double v = 0.0;
                    function_.values(q, 1, &v);
                    return v;
                };
                refineCrossing<N>(valueAt, x0, f0, x1, f1, options_.refineTolerance, options_.refineIterations, point);
            }

            // Tests the distinct candidates of \e parts, records the crossings, returns the edges to
            // expand next.
            std::vector<EdgeKey> test(std::vector<std::vector<EdgeKey>> &parts)
            {
                if (stopped_)
                    return {};
                std::vector<EdgeKey> candidates;
                if (!dedupe(parts, candidates, threads_, options_.shouldStop))
                {
                    stopped_ = true;
                    return {};
                }
                evaluateVertices(candidates);
                if (stopped_)
                    return {};
                std::vector<std::vector<Crossing<N>>> crossings(threads_);
                parallelFor(candidates.size(), threads_, [&](std::size_t begin, std::size_t end, std::size_t slice) {
                    for (std::size_t c = begin; c < end && !stopRequested(c - begin); ++c)
                    {
                        const Edge<N> e = coxeter::unpackEdgeKey<N>(candidates[c]);
                        const Vertex<N> w = coxeter::edgeEnd<N>(e);
                        const double f0 = *vertexValues_.find(vertexKey<N>(e.base));
                        const double f1 = *vertexValues_.find(vertexKey<N>(w));
                        if (!crosses(f0, f1))
                            continue;
                        Crossing<N> x{};
                        x.candidate = c;
                        double x0[N], x1[N];
                        coxeter::cartesian<N>(map_, e.base, x0);
                        coxeter::cartesian<N>(map_, w, x1);
                        crossingPoint<N>(x0, x1, f0, f1, x.point);
                        if (options_.refinePoints && f0 != f1)
                            refine(x0, f0, x1, f1, x.point);
                        x.outsideBox = bounds_.reachesOutside(x0, x1);
                        x.beyondMargin = bounds_.beyondMargin(x0, x1);
                        crossings[slice].push_back(x);
                    }
                });
                if (stopped_)
                    return {};  // partial: the trace is cut short and discarded
                tested_.reserve(tested_.size() + candidates.size());
                // Serial, and millions of keys in a 6-D level: polled like the parallel stages.
                for (std::size_t c = 0; c < candidates.size(); ++c)
                {
                    if (stopRequested(c))
                        return {};
                    tested_.insert(candidates[c], 1);
                }
                result_.statistics.edgesTested += candidates.size();

                std::vector<EdgeKey> frontier;
                for (const auto &slice : crossings)
                    for (const Crossing<N> &x : slice)
                    {
                        if (result_.edges.size() >= options_.maxEdges)
                        {
                            result_.truncated = true;
                            return {};
                        }
                        result_.edges.push_back(candidates[x.candidate]);
                        result_.points.insert(result_.points.end(), x.point, x.point + N);
                        result_.leavesBounds = result_.leavesBounds || x.outsideBox;
                        if (x.beyondMargin)
                            ++result_.statistics.edgesBeyondBounds;
                        else
                            frontier.push_back(candidates[x.candidate]);
                    }
                return frontier;
            }

            const manifold::ImplicitFunction &function_;
            coxeter::LatticeMap<N> map_;
            TracingOptions options_;
            unsigned threads_;
            BoundsTest<N> bounds_;
            mutable std::atomic<bool> stopped_{false};
            KeyTable<double> vertexValues_;
            KeyTable<std::uint8_t> tested_;
            TracedManifold result_;
        };

        void checkInputs(const manifold::ImplicitFunction &function, const coxeter::CoxeterTriangulation &triangulation,
                         const Eigen::MatrixXd &seeds, const BoundsBox &bounds)
        {
            const int n = triangulation.dimension();
            auto mismatch = [n](const std::string &what, long got) {
                return std::invalid_argument("traceManifold: " + what + " has dimension " + std::to_string(got) +
                                             "; the triangulation has " + std::to_string(n));
            };
            if (function.dimension() != n)
                throw mismatch("the function", function.dimension());
            if (seeds.cols() != n)
                throw mismatch("seeds (columns)", seeds.cols());
            if (bounds.lower.size() != n)
                throw mismatch("bounds.lower", bounds.lower.size());
            if (bounds.upper.size() != n)
                throw mismatch("bounds.upper", bounds.upper.size());
            for (int i = 0; i < n; ++i)
                if (!(bounds.lower(i) <= bounds.upper(i)) || !std::isfinite(bounds.lower(i)) ||
                    !std::isfinite(bounds.upper(i)))
                    throw std::invalid_argument("traceManifold: bounds on axis " + std::to_string(i) + " are [" +
                                                std::to_string(bounds.lower(i)) + ", " +
                                                std::to_string(bounds.upper(i)) +
                                                "]; expected finite lower <= upper");
        }
    }  // namespace

    TracedManifold traceManifold(const manifold::ImplicitFunction &function,
                                 const coxeter::CoxeterTriangulation &triangulation, const Eigen::MatrixXd &seeds,
                                 const BoundsBox &bounds, const TracingOptions &options)
    {
        checkInputs(function, triangulation, seeds, bounds);
        if (options.traceWith)
        {
            TracingOptions plain = options;
            plain.traceWith = nullptr;
            return options.traceWith(triangulation, seeds, bounds, plain);
        }
        return coxeter::dispatchDimension(triangulation.dimension(), [&](auto n) {
            constexpr int N = decltype(n)::value;
            return Tracer<N>(function, triangulation, bounds, options).run(seeds);
        });
    }
}  // namespace ompl_infeas::tracing
