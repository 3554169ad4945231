#include "ompl_infeas/proof/facet_certification.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ompl_infeas/core/parallel_for.h"
#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/proof/edge_runs.h"
#include "ompl_infeas/proof/failure_bound.h"
#include "ompl_infeas/proof/surface_facets.h"
#include "ompl_infeas/scene/sphere_speed.h"

namespace ompl_infeas::proof
{
    namespace
    {
        /// A tally's counts, which a run's marks keep (RunMark).
        struct TallyCounts
        {
            std::size_t certified{0}, freeFacets{0}, uncertified{0}, pieces{0}, outside{0};
            int deepest{0};
        };

        /// What one worker found; merged in slice order.
        struct Tally : TallyCounts
        {
            std::vector<Eigen::VectorXd> freeExamples, uncertifiedExamples;
        };

        /// A run's counts as they stood after one of its edges: where the run is cut back to when
        /// that edge is the last one certification needed (detail::FailureBound).
        struct RunMark
        {
            std::size_t edge{0}, facets{0}, onDevice{0};
            TallyCounts counts;
            std::size_t freeExamples{0}, uncertifiedExamples{0}, kept{0};
        };

        /// What one run of consecutive edges (detail::EdgeRuns) gave, whichever worker took it.
        template <int N>
        struct RunTally
        {
            std::size_t begin{0}, end{0};  // the edges [begin, end) examined
            std::size_t facets{0};
            std::size_t onDevice{0};  // facets certified by the device's examination
            Tally tally;
            std::vector<SimplexValues<N>> uncertified;  // kept for the retry
            std::size_t edgeFailures{0};  // failed facets of the edge being examined
            std::vector<RunMark> marks;   // after each edge with failures, in edge order

            RunMark markAfter(std::size_t edge) const
            {
                return RunMark{edge,
                               facets,
                               onDevice,
                               tally,
                               tally.freeExamples.size(),
                               tally.uncertifiedExamples.size(),
                               uncertified.size()};
            }

            /// Back to how the run stood after the marked edge, as if it had stopped there.
            void cutBackTo(const RunMark &m)
            {
                end = m.edge + 1;
                facets = m.facets;
                onDevice = m.onDevice;
                static_cast<TallyCounts &>(tally) = m.counts;
                tally.freeExamples.resize(m.freeExamples);
                tally.uncertifiedExamples.resize(m.uncertifiedExamples);
                uncertified.resize(m.kept);
            }

            /// Facets the device certified, with its walks' counts (a facet's or an edge's).
            void creditDevice(std::size_t count, std::size_t pieces, std::size_t outside, int deepest)
            {
                facets += count;
                onDevice += count;
                tally.certified += count;
                tally.pieces += pieces;
                tally.outside += outside;
                tally.deepest = std::max(tally.deepest, deepest);
            }
        };

        template <int N>
        class Certifier
        {
        public:
            Certifier(const CertificationTables &tables, const CertificationOptions &options, const InfeasibilityProof &proof)
              : geometry_(pieceGeometry<N>(tables)), settings_(tables.settings), options_(options), proof_(proof)
            {
            }

            /// Certifies one facet (the surface inside one fine simplex); false when it is not.
            bool facet(const SimplexValues<N> &simplex, Tally &tally) const
            {
                GrowingPieceStack<N> stack;  // proof/certification_tables.h
                FacetOutcome<N> outcome;
                walkFacet(geometry_, settings_, simplex, stack, outcome);
                tally.pieces += outcome.pieces;
                tally.outside += outcome.outside;
                tally.deepest = std::max(tally.deepest, outcome.deepest);
                switch (outcome.verdict)
                {
                    case FacetVerdict::Certified:
                        ++tally.certified;
                        return true;
                    case FacetVerdict::Free:
                        ++tally.freeFacets;
                        if (tally.freeExamples.size() < options_.examples)
                            tally.freeExamples.push_back(proof_.toConfiguration(outcome.where));
                        return false;
                    case FacetVerdict::Uncertified:
                    case FacetVerdict::Overflow:  // a growing stack does not overflow
                        ++tally.uncertified;
                        if (tally.uncertifiedExamples.size() < options_.examples)
                            tally.uncertifiedExamples.push_back(proof_.toConfiguration(outcome.where));
                        return false;
                }
                return false;
            }

        private:
            const PieceGeometry<N> geometry_;
            const PieceSettings settings_;
            const CertificationOptions &options_;
            const InfeasibilityProof &proof_;
        };

        // Appends \p from to \p into while it holds fewer than \p most: the first examples in
        // the order the tallies are merged.
        void keepExamples(std::vector<Eigen::VectorXd> &from, std::vector<Eigen::VectorXd> &into, std::size_t most)
        {
            for (Eigen::VectorXd &q : from)
                if (into.size() < most)
                    into.push_back(std::move(q));
        }

        // Every uncertified facet of a complete first pass (all of them are kept when there are
        // at most retryFacets), examined again on the CPU with the larger budget; the free facets
        // are not (nothing can certify them). The workers take the facets one at a time, since
        // a few take the whole budget and most a few pieces, and each facet's tally is merged in
        // the first pass's order, so the counts and examples are one worker's.
        template <int N>
        void retryUncertified(const InfeasibilityProof &proof, const CertificationTables &tables,
                              const CertificationOptions &options,
                              const std::vector<std::vector<SimplexValues<N>>> &uncertified, FacetCertification &out)
        {
            CertificationTables patient = tables;
            patient.settings.maxPiecesPerFacet = std::max(options.retryPiecesPerFacet, options.maxPiecesPerFacet);
            const Certifier<N> certifier(patient, options, proof);
            std::vector<const SimplexValues<N> *> facets;
            for (const auto &slice : uncertified)
                for (const SimplexValues<N> &simplex : slice)
                    facets.push_back(&simplex);
            std::vector<Tally> tallies(facets.size());
            std::atomic<std::size_t> next{0};
            const unsigned threads =
                static_cast<unsigned>(std::min<std::size_t>(resolveThreadCount(options.threads), facets.size()));
            parallelFor(
                threads, threads,
                [&](std::size_t, std::size_t, std::size_t) {
                    for (std::size_t k = next++; k < facets.size(); k = next++)
                    {
                        if (certifier.facet(*facets[k], tallies[k]) && options.onFacet)
                            options.onFacet(&facets[k]->x[0][0], facets[k]->f, N, true);
                    }
                },
                1);
            std::vector<Eigen::VectorXd> uncertifiedExamples;
            for (std::size_t k = 0; k < facets.size(); ++k)
            {
                Tally &retry = tallies[k];
                if (retry.certified > 0)
                {
                    --out.uncertified;
                    ++out.certified;
                }
                else if (retry.freeFacets > 0)
                {
                    --out.uncertified;
                    ++out.freeFacets;
                }
                out.pieces += retry.pieces;
                out.piecesOutsideLimits += retry.outside;
                out.deepest = std::max(out.deepest, retry.deepest);
                // The first pass's free points stay (they were not retried); every uncertified
                // facet was, so its examples are the retry's.
                keepExamples(retry.freeExamples, out.freeExamples, options.examples);
                keepExamples(retry.uncertifiedExamples, uncertifiedExamples, options.examples);
            }
            out.uncertifiedExamples = std::move(uncertifiedExamples);
        }

        /// An examiner from \e factory, or null where none is set or it cannot be made (the CPU
        /// then examines every facet: the same verdicts, only slower).
        template <class Examiner, class Factory, class... Tables>
        Examiner makeExaminer(const Factory &factory, const Tables &...tables)
        {
            if (!factory)
                return nullptr;
            try
            {
                return factory(tables...);
            }
            catch (const std::exception &)
            {
                return nullptr;
            }
        }

        template <int N>
        FacetCertification certify(const InfeasibilityProof &proof, const CertificationTables &tables,
                                   const CertificationOptions &options)
        {
            const manifold::RbfFunction f = proof.function();
            const coxeter::LatticeMap<N> map = proof.triangulation().latticeMap<N>();
            const Certifier<N> certifier(tables, options, proof);
            const SurfaceTables surface = surfaceTables(proof, f);
            const EdgeBatchExaminer edgeExaminer =
                options.onFacet ? nullptr : makeExaminer<EdgeBatchExaminer>(options.edgeExaminer, tables, surface);
            std::atomic<bool> edgeExaminerFailed{false};
            // The facet examiner only where whole edges are not examined: each examiner holds a
            // device's copy of the tables, and the edge path never calls it.
            const FacetBatchExaminer examiner =
                edgeExaminer ? nullptr : makeExaminer<FacetBatchExaminer>(options.batchExaminer, tables);
            std::atomic<bool> examinerFailed{false};
            // Workers as before (at most one per 64 edges); the edges handed out in runs
            // (proof/edge_runs.h): a CPU worker's an eighth of its share, so that
            // the last runs end about together, and the device's as long as its speed warrants.
            // Not shorter: each worker caches M at the vertices it meets, and runs scattered
            // over the surface meet more of them (runs of 1,024 edges: 16 workers on a 5-D
            // proof of 2.59 million edges held 510 MB where one slice each held 295 MB, and took
            // 6% longer; an eighth: 314 MB, as fast; certify_bench, 2-core VM, 2026-12-23).
            const std::size_t edgeCount = proof.edges.size();
            const std::size_t workers = std::max<std::size_t>(
                1, std::min<std::size_t>({resolveThreadCount(options.threads), edgeCount, edgeCount / 64}));
            const std::size_t cpuRun = std::clamp<std::size_t>(edgeCount / (workers * 8), 1, std::size_t{1} << 16);
            detail::EdgeRuns schedule(edgeCount, workers, cpuRun, std::max<std::size_t>(1, options.batchEdges));
            std::vector<std::vector<RunTally<N>>> runs(workers);
            std::atomic<bool> stopped{false};  // by shouldStop: the rest unexamined
            // After maxFailures failed facets, the first that many in edge order (failure_bound.h).
            detail::FailureBound bound(options.maxFailures);
            const std::size_t stride = std::max<std::size_t>(1, options.edgeStride);
            const std::size_t batchFacets = std::max<std::size_t>(1, options.batchFacets);
            using Clock = std::chrono::steady_clock;
            const auto secondsSince = [](Clock::time_point t) {
                return std::chrono::duration<double>(Clock::now() - t).count();
            };
            parallelFor(
                workers, static_cast<unsigned>(workers),
                [&](std::size_t, std::size_t, std::size_t worker) {
                    SurfaceFacets<N> facetsOf(proof, f, map);
                    std::size_t polled = 0;  // edges since worker 0 last polled shouldStop
                    // Whether to go on to edge e: not beyond the failures' bound, and the
                    // termination condition, polled by one worker only, every 256 of its edges.
                    auto goOn = [&](std::size_t e) {
                        if (e > bound.edge())
                            return false;
                        if (worker == 0 && options.shouldStop && polled++ % 256 == 0 && options.shouldStop())
                            stopped = true;
                        return !stopped;
                    };
                    // Edge e's facets are all settled: its failures count toward the bound.
                    auto endEdge = [&](RunTally<N> &run, std::size_t e) {
                        if (run.edgeFailures == 0)
                            return;
                        run.marks.push_back(run.markAfter(e));
                        bound.add(e, run.edgeFailures);
                        run.edgeFailures = 0;
                    };
                    // One facet's verdict; precheck: the device's, if it certified the facet.
                    auto settle = [&](RunTally<N> &run, const SimplexValues<N> &simplex, const FacetPrecheck *precheck) {
                        Tally &tally = run.tally;
                        bool certified = false;
                        if (precheck != nullptr && precheck->certified != 0)
                        {
                            run.creditDevice(1, precheck->pieces, precheck->outside, precheck->deepest);
                            certified = true;
                        }
                        else
                        {
                            ++run.facets;
                            const std::size_t freeBefore = tally.freeFacets;
                            certified = certifier.facet(simplex, tally);
                            if (!certified && tally.freeFacets == freeBefore && run.uncertified.size() < options.retryFacets)
                                run.uncertified.push_back(simplex);
                        }
                        if (options.onFacet)
                            options.onFacet(&simplex.x[0][0], simplex.f, N, certified);
                        if (!certified)
                            ++run.edgeFailures;
                    };
                    // A run walked here, edge by edge, without the device; returns the first edge
                    // it did not examine.
                    auto walk = [&](RunTally<N> &run, std::size_t begin, std::size_t end) {
                        std::size_t e = begin;
                        for (; e < end && goOn(e); ++e)
                            if (e % stride == 0)
                            {
                                facetsOf.forEachOwned(e, [&](const SimplexValues<N> &s) { settle(run, s, nullptr); });
                                endEdge(run, e);
                            }
                        return e;
                    };
                    // A run's whole edges examined there (the device's turn held), then the facets
                    // of those it did not certify walked here, edge by edge in order.
                    std::vector<EdgePrecheck> edgeChecks;
                    auto byEdges = [&](RunTally<N> &run, std::size_t begin, std::size_t end) {
                        const Clock::time_point t = Clock::now();
                        bool examined = true;
                        edgeChecks.assign(end - begin, EdgePrecheck{});
                        try
                        {
                            edgeExaminer(begin, end - begin, stride, edgeChecks.data());
                        }
                        catch (const std::exception &)
                        {
                            edgeExaminerFailed = true;  // this run and the rest on the CPU
                            examined = false;
                        }
                        schedule.releaseDevice();
                        if (examined)
                            schedule.recordDevice(end - begin, secondsSince(t));
                        std::size_t e = begin;
                        for (; e < end && goOn(e); ++e)
                        {
                            if (e % stride != 0)
                                continue;
                            const EdgePrecheck *check = examined ? &edgeChecks[e - begin] : nullptr;
                            if (check != nullptr && check->certified != 0)
                            {
                                run.creditDevice(check->facets, check->pieces, check->outside, check->deepest);
                                continue;
                            }
                            facetsOf.forEachOwned(e, [&](const SimplexValues<N> &s) { settle(run, s, nullptr); });
                            endEdge(run, e);
                        }
                        return e;
                    };
                    // A run's facets gathered in batches, examined there (the device's turn held
                    // until the last), and settled in the same order, edge by edge.
                    std::vector<SimplexValues<N>> batch;
                    std::vector<std::size_t> edgeOf;
                    std::vector<FacetPrecheck> prechecks;
                    auto byFacets = [&](RunTally<N> &run, std::size_t begin, std::size_t end) {
                        const Clock::time_point t = Clock::now();
                        double examining = 0.0;
                        std::size_t gathered = begin;        // edges [begin, gathered) are in batches
                        std::optional<std::size_t> haltedAt;  // the first edge goOn turned down
                        auto settleBatch = [&]() {
                            bool examined = !examinerFailed;
                            if (examined)
                            {
                                const Clock::time_point call = Clock::now();
                                prechecks.assign(batch.size(), FacetPrecheck{});
                                try
                                {
                                    examiner(&batch.front().x[0][0], batch.size(), prechecks.data());
                                }
                                catch (const std::exception &)
                                {
                                    examinerFailed = true;  // this batch and the rest on the CPU
                                    examined = false;
                                }
                                examining += secondsSince(call);
                            }
                            for (std::size_t i = 0; i < batch.size(); ++i)
                            {
                                if (i == 0 || edgeOf[i] != edgeOf[i - 1])
                                {
                                    if (i > 0)
                                        endEdge(run, edgeOf[i - 1]);
                                    if (!goOn(edgeOf[i]))
                                    {
                                        haltedAt = edgeOf[i];
                                        break;
                                    }
                                }
                                settle(run, batch[i], examined ? &prechecks[i] : nullptr);
                            }
                            if (!haltedAt && !batch.empty())
                                endEdge(run, edgeOf.back());
                            batch.clear();
                            edgeOf.clear();
                        };
                        for (std::size_t e = begin; e < end && !haltedAt && !stopped && e <= bound.edge(); ++e)
                        {
                            gathered = e + 1;
                            if (e % stride != 0)
                                continue;
                            facetsOf.forEachOwned(e, [&](const SimplexValues<N> &s) {
                                batch.push_back(s);
                                edgeOf.push_back(e);
                            });
                            if (batch.size() >= batchFacets)
                                settleBatch();
                        }
                        if (!haltedAt && !batch.empty())
                            settleBatch();
                        schedule.releaseDevice();
                        // The gathering is the device's cost too: the CPU walks those edges anyway.
                        if (!examinerFailed && examining > 0.0)
                            schedule.recordDevice(end - begin, secondsSince(t));
                        return haltedAt ? *haltedAt : gathered;
                    };
                    while (!stopped)
                    {
                        const bool usable = edgeExaminer ? !edgeExaminerFailed : examiner && !examinerFailed;
                        const bool device = usable && schedule.takeDevice();
                        std::size_t begin = 0, end = 0;
                        // Runs are claimed in edge order: once one begins beyond the bound, all do.
                        if (!schedule.claim(device ? schedule.deviceRun() : schedule.cpuRun(), begin, end) ||
                            begin > bound.edge())
                        {
                            if (device)
                                schedule.releaseDevice();
                            break;
                        }
                        runs[worker].push_back(RunTally<N>{});
                        RunTally<N> &run = runs[worker].back();
                        run.begin = begin;
                        if (device && edgeExaminer)
                            run.end = byEdges(run, begin, end);
                        else if (device)
                            run.end = byFacets(run, begin, end);
                        else
                        {
                            const Clock::time_point t = Clock::now();
                            run.end = walk(run, begin, end);
                            schedule.recordCpu(run.end - begin, secondsSince(t));
                        }
                    }
                },
                1);
            // The runs in edge order: the counts, the first examples and the facets kept for
            // the retry are those of one worker walking every edge in order, up to the failures'
            // bound where there is one.
            std::vector<RunTally<N>> ordered;
            for (std::vector<RunTally<N>> &mine : runs)
                for (RunTally<N> &run : mine)
                    ordered.push_back(std::move(run));
            std::sort(ordered.begin(), ordered.end(),
                      [](const RunTally<N> &a, const RunTally<N> &b) { return a.begin < b.begin; });
            const std::size_t last = bound.edge();  // the last edge needed
            const bool bounded = last != detail::FailureBound::none();
            // Every edge needed examined, or the certification says it stopped: a facet never
            // examined must never count toward "certified" (complete() compares certified with facets).
            if (!stopped)
            {
                std::size_t covered = 0;  // edges [0, covered) examined
                for (const RunTally<N> &run : ordered)
                {
                    if (run.begin != covered || run.end <= run.begin)
                        break;
                    covered = run.end;
                }
                if (covered < (bounded ? last + 1 : edgeCount))
                    throw std::logic_error("certifyFacets: edge " + std::to_string(covered) + " of " +
                                           std::to_string(edgeCount) + " was not examined");
            }
            FacetCertification out;
            out.stopped = stopped || (bounded && last + 1 < edgeCount);
            out.sampled = stride > 1;
            std::vector<std::vector<SimplexValues<N>>> uncertified;  // kept for the retry
            for (RunTally<N> &run : ordered)
            {
                if (bounded && run.begin > last)
                    break;
                if (bounded && run.end > last + 1)
                {
                    // The run that holds the last edge needed went on past it before the bound
                    // came down there: back to where it stood after that edge.
                    const auto mark = std::find_if(run.marks.begin(), run.marks.end(),
                                                   [last](const RunMark &m) { return m.edge == last; });
                    if (mark == run.marks.end())
                        throw std::logic_error("certifyFacets: the failures' last edge " + std::to_string(last) +
                                               " has no mark in its run");
                    run.cutBackTo(*mark);
                }
                Tally &t = run.tally;
                out.facets += run.facets;
                out.facetsOnDevice += run.onDevice;
                out.certified += t.certified;
                out.freeFacets += t.freeFacets;
                out.uncertified += t.uncertified;
                out.pieces += t.pieces;
                out.piecesOutsideLimits += t.outside;
                out.deepest = std::max(out.deepest, t.deepest);
                keepExamples(t.freeExamples, out.freeExamples, options.examples);
                keepExamples(t.uncertifiedExamples, out.uncertifiedExamples, options.examples);
                uncertified.push_back(std::move(run.uncertified));
            }
            // Free facets or not: the patch rounds place patches at the uncertified examples, and
            // one at a facet a larger budget certifies moves the surface for nothing (the Schunk
            // key's rounds left ~700 such facets round after round beside a few dozen free ones).
            if (!out.stopped && out.uncertified > 0 && out.uncertified <= options.retryFacets)
                retryUncertified(proof, tables, options, uncertified, out);
            return out;
        }
    }  // namespace

    CertificationTables certificationTables(const InfeasibilityProof &proof, const CertificationModel &model,
                                            const CertificationOptions &options)
    {
        const int n = proof.dimension;
        if (model.lower.size() != n || model.upper.size() != n)
            throw std::invalid_argument("certifyFacets: the model's joint limits (" +
                                        std::to_string(model.lower.size()) + ") and the proof (" +
                                        std::to_string(n) + ") disagree in dimension");
        CertificationTables t;
        t.dimension = n;
        t.view = model.view;
        t.settings = PieceSettings{options.maxDepth,
                                   static_cast<unsigned long long>(options.maxPiecesPerFacet),
                                   options.localBounds,
                                   options.firstOrder,
                                   options.multiPair,
                                   options.vertexWitnessesFirst,
                                   options.slack + model.sphereSlack};
        const auto copy = [n](const Eigen::VectorXd &v) { return std::vector<double>(v.data(), v.data() + n); };
        t.proofLower = copy(proof.lower);
        t.proofWidth = copy(proof.width);
        t.lower = copy(model.lower);
        t.upper = copy(model.upper);
        // Prismatic travel: the limits, widened by a cube width (pieces reach a little beyond the
        // cube), so the bound holds wherever a piece can be.
        t.travel.resize(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i)
            t.travel[i] = std::max(std::abs(model.lower(i)), std::abs(model.upper(i))) + std::abs(proof.width(i));
        const auto spheres = static_cast<std::size_t>(std::max(0, model.view.sphereCount));
        t.unitSpeed.assign(spheres * n, 0.0);
        t.curvature.assign(spheres * n * n, 0.0);
        std::vector<double> speed(static_cast<std::size_t>(n));
        for (std::size_t k = 0; k < spheres; ++k)
        {
            scene::sphereSpeedBounds(model.view, static_cast<int>(k), t.travel.data(), n, speed.data());
            for (int i = 0; i < n; ++i)
                t.unitSpeed[k * n + i] = speed[i] * std::abs(proof.width(i));
            scene::sphereCurvatureBounds(model.view, static_cast<int>(k), t.travel.data(), n,
                                         t.curvature.data() + k * n * n);
        }
        return t;
    }

    CertificationModel certificationModel(const scene::Scene &scene)
    {
        CertificationModel model;
        model.view = scene.view();
        const auto n = static_cast<Eigen::Index>(scene.dimension());
        model.lower = Eigen::Map<const Eigen::VectorXd>(scene.robot.lower.data(), n);
        model.upper = Eigen::Map<const Eigen::VectorXd>(scene.robot.upper.data(), n);
        model.sphereSlack = scene.heldSphereSlack;
        return model;
    }

    FacetBatchExaminer hostFacetExaminer(const CertificationTables &tables, unsigned threads)
    {
        return coxeter::dispatchDimension(tables.dimension, [&](auto n) -> FacetBatchExaminer {
            constexpr int N = decltype(n)::value;
            // The examiner keeps its own copy of the tables: the geometry points into it.
            auto kept = std::make_shared<const CertificationTables>(tables);
            return [kept, threads](const double *simplices, std::size_t count, FacetPrecheck *out) {
                const PieceGeometry<N> g = pieceGeometry<N>(*kept);
                constexpr std::size_t values = (N + 1) * (N + 1);
                parallelFor(count, resolveThreadCount(threads), [&](std::size_t begin, std::size_t end, std::size_t) {
                    for (std::size_t i = begin; i < end; ++i)
                        out[i] = precheckFacet<N>(g, kept->settings, simplices + i * values);
                });
            };
        });
    }

    SurfaceTables surfaceTables(const InfeasibilityProof &proof, const manifold::RbfFunction &function)
    {
        SurfaceTables t;
        t.dimension = proof.dimension;
        t.function = function.view();
        coxeter::dispatchDimension(proof.dimension, [&](auto n) {
            constexpr int N = decltype(n)::value;
            const coxeter::LatticeMap<N> map = proof.triangulation().latticeMap<N>();
            t.matrix.assign(map.matrix, map.matrix + N * N);
            t.inverse.assign(map.inverse, map.inverse + N * N);
            t.offset.assign(map.offset, map.offset + N);
            return 0;
        });
        t.edges = proof.edges.data();
        t.edgeCount = proof.edges.size();
        return t;
    }

    EdgeBatchExaminer hostEdgeExaminer(const CertificationTables &tables, const SurfaceTables &surface,
                                       unsigned threads)
    {
        return coxeter::dispatchDimension(tables.dimension, [&](auto n) -> EdgeBatchExaminer {
            constexpr int N = decltype(n)::value;
            auto kept = std::make_shared<const CertificationTables>(tables);
            const coxeter::LatticeMap<N> map = latticeMapOf<N>(surface);
            return [kept, surface, map, threads](std::size_t first, std::size_t count, std::size_t stride,
                                                 EdgePrecheck *out) {
                const PieceGeometry<N> g = pieceGeometry<N>(*kept);
                parallelFor(count, resolveThreadCount(threads), [&](std::size_t begin, std::size_t end, std::size_t) {
                    for (std::size_t i = begin; i < end; ++i)
                        out[i] = (first + i) % stride != 0
                                     ? EdgePrecheck{}
                                     : precheckEdge<N>(g, kept->settings, map, surface.function, surface.edges,
                                                       surface.edgeCount, first + i);
                });
            };
        });
    }

    FacetCertification certifyFacets(const InfeasibilityProof &proof, const CertificationModel &model,
                                     const CertificationOptions &options)
    {
        const CertificationTables tables = certificationTables(proof, model, options);
        return coxeter::dispatchDimension(proof.dimension,
                                          [&](auto n) { return certify<decltype(n)::value>(proof, tables, options); });
    }

    bool fewerFailures(const FacetCertification &a, const FacetCertification &b)
    {
        if (a.stopped != b.stopped)
            return !a.stopped;
        const double failedA = static_cast<double>(a.freeFacets + a.uncertified);
        const double failedB = static_cast<double>(b.freeFacets + b.uncertified);
        if (!a.stopped)
            return failedA < failedB;
        // Cross-multiplied shares: one that examined no facet is neither more nor less than another.
        return failedA * static_cast<double>(b.facets) < failedB * static_cast<double>(a.facets);
    }

    std::string describe(const FacetCertification &c)
    {
        std::ostringstream s;
        s << c.certified << " of " << c.facets << " facets certified";
        if (c.freeFacets > 0)
            s << ", " << c.freeFacets << " with a collision-free point";
        if (c.uncertified > 0)
            s << ", " << c.uncertified << " without a witness";
        if (c.stopped)
            s << ", stopped before the rest";
        if (c.sampled)
            s << ", a sample of the facets";
        s << " (" << c.pieces << " pieces, " << c.piecesOutsideLimits << " beyond the joint limits, bisection depth "
          << c.deepest;
        if (c.facetsOnDevice > 0)
            s << ", " << c.facetsOnDevice << " facets certified by the device's examination";
        s << ")";
        return s.str();
    }
}  // namespace ompl_infeas::proof
