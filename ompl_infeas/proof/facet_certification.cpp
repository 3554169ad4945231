#include "ompl_infeas/proof/facet_certification.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "ompl_infeas/core/parallel_for.h"
#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/proof/surface_facets.h"
#include "ompl_infeas/scene/sphere_speed.h"

namespace ompl_infeas::proof
{
    namespace
    {
        /// What one worker found; merged in slice order.
        struct Tally
        {
            std::size_t certified{0}, freeFacets{0}, uncertified{0}, pieces{0}, outside{0};
            int deepest{0};
            std::vector<Eigen::VectorXd> freeExamples, uncertifiedExamples;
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

        // Every uncertified facet of a complete first pass (all of them are kept when there are
        // at most retryFacets), examined again on the CPU with the larger budget, in order.
        template <int N>
        void retryUncertified(const InfeasibilityProof &proof, const CertificationTables &tables,
                              const CertificationOptions &options,
                              const std::vector<std::vector<SimplexValues<N>>> &uncertified, FacetCertification &out)
        {
            CertificationTables patient = tables;
            patient.settings.maxPiecesPerFacet = std::max(options.retryPiecesPerFacet, options.maxPiecesPerFacet);
            const Certifier<N> certifier(patient, options, proof);
            Tally retry;
            for (const auto &slice : uncertified)
                for (const SimplexValues<N> &simplex : slice)
                {
                    const std::size_t freeBefore = retry.freeFacets;
                    if (certifier.facet(simplex, retry))
                    {
                        --out.uncertified;
                        ++out.certified;
                        if (options.onFacet)
                            options.onFacet(&simplex.x[0][0], simplex.f, N, true);
                    }
                    else if (retry.freeFacets > freeBefore)
                    {
                        --out.uncertified;
                        ++out.freeFacets;
                    }
                }
            out.pieces += retry.pieces;
            out.piecesOutsideLimits += retry.outside;
            out.deepest = std::max(out.deepest, retry.deepest);
            out.freeExamples = std::move(retry.freeExamples);
            out.uncertifiedExamples = std::move(retry.uncertifiedExamples);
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
            const unsigned threads = resolveThreadCount(options.threads);
            std::vector<Tally> tallies(threads);
            std::vector<std::size_t> facets(threads, 0);
            std::vector<std::vector<SimplexValues<N>>> uncertified(threads);  // kept for the retry
            std::atomic<bool> stopped{false};
            std::atomic<std::size_t> failures{0};
            const std::size_t stride = std::max<std::size_t>(1, options.edgeStride);
            const std::size_t batchFacets = std::max<std::size_t>(1, options.batchFacets);
            // Each facet once (SurfaceFacets), the edges split among the threads.
            parallelFor(
                proof.edges.size(), threads,
                [&](std::size_t begin, std::size_t end, std::size_t slice) {
                    SurfaceFacets<N> facetsOf(proof, f, map);
                    // One facet's verdict, in the order the edges own them; precheck: the
                    // examiner's, if it certified the facet.
                    auto settle = [&](const SimplexValues<N> &simplex, const FacetPrecheck *precheck) {
                        ++facets[slice];
                        Tally &tally = tallies[slice];
                        bool certified = false;
                        if (precheck != nullptr && precheck->certified != 0)
                        {
                            tally.pieces += precheck->pieces;
                            tally.outside += precheck->outside;
                            tally.deepest = std::max(tally.deepest, precheck->deepest);
                            ++tally.certified;
                            certified = true;
                        }
                        else
                        {
                            const std::size_t freeBefore = tally.freeFacets;
                            certified = certifier.facet(simplex, tally);
                            if (!certified && tally.freeFacets == freeBefore &&
                                uncertified[slice].size() < options.retryFacets)
                                uncertified[slice].push_back(simplex);
                        }
                        if (options.onFacet)
                            options.onFacet(&simplex.x[0][0], simplex.f, N, certified);
                        if (!certified && options.maxFailures > 0 && ++failures >= options.maxFailures)
                            stopped = true;  // the proof cannot reach certified: enough said
                    };
                    // Whether to go on to edge e: the termination condition is polled by one
                    // thread only, every 256 edges.
                    auto goOn = [&](std::size_t e) {
                        if (slice == 0 && (e - begin) % 256 == 0 && options.shouldStop && options.shouldStop())
                            stopped = true;
                        return !stopped;
                    };
                    if (edgeExaminer)
                    {
                        // Whole edges examined there; the facets of the rest walked here, edge by
                        // edge in order, as without an examiner.
                        const std::size_t batchEdges = std::max<std::size_t>(1, options.batchEdges);
                        std::vector<EdgePrecheck> edgeChecks;
                        for (std::size_t first = begin; first < end && !stopped; first += batchEdges)
                        {
                            const std::size_t count = std::min(batchEdges, end - first);
                            bool examined = !edgeExaminerFailed;
                            if (examined)
                            {
                                edgeChecks.assign(count, EdgePrecheck{});
                                try
                                {
                                    edgeExaminer(first, count, stride, edgeChecks.data());
                                }
                                catch (const std::exception &)
                                {
                                    edgeExaminerFailed = true;
                                    examined = false;
                                }
                            }
                            for (std::size_t e = first; e < first + count; ++e)
                            {
                                if (!goOn(e))
                                    break;
                                if (e % stride != 0)
                                    continue;
                                const EdgePrecheck *check = examined ? &edgeChecks[e - first] : nullptr;
                                if (check != nullptr && check->certified != 0)
                                {
                                    Tally &tally = tallies[slice];
                                    facets[slice] += check->facets;
                                    tally.certified += check->facets;
                                    tally.pieces += check->pieces;
                                    tally.outside += check->outside;
                                    tally.deepest = std::max(tally.deepest, check->deepest);
                                    continue;
                                }
                                facetsOf.forEachOwned(e, [&](const SimplexValues<N> &simplex) { settle(simplex, nullptr); });
                            }
                        }
                        return;
                    }
                    if (!examiner)
                    {
                        for (std::size_t e = begin; e < end && goOn(e); ++e)
                            if (e % stride == 0)
                                facetsOf.forEachOwned(e, [&](const SimplexValues<N> &simplex) { settle(simplex, nullptr); });
                        return;
                    }
                    // With an examiner the facets are gathered in batches, examined there, and
                    // settled in the same order, edge by edge, as without one.
                    std::vector<SimplexValues<N>> batch;
                    std::vector<std::size_t> edgeOf;
                    std::vector<FacetPrecheck> prechecks;
                    auto settleBatch = [&]() {
                        bool examined = !examinerFailed;
                        if (examined)
                        {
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
                        }
                        for (std::size_t i = 0; i < batch.size(); ++i)
                        {
                            if ((i == 0 || edgeOf[i] != edgeOf[i - 1]) && !goOn(edgeOf[i]))
                                break;
                            settle(batch[i], examined ? &prechecks[i] : nullptr);
                        }
                        batch.clear();
                        edgeOf.clear();
                    };
                    for (std::size_t e = begin; e < end && !stopped; ++e)
                    {
                        if (e % stride != 0)
                            continue;
                        facetsOf.forEachOwned(e, [&](const SimplexValues<N> &simplex) {
                            batch.push_back(simplex);
                            edgeOf.push_back(e);
                        });
                        if (batch.size() >= batchFacets)
                            settleBatch();
                    }
                    if (!batch.empty())
                        settleBatch();
                },
                64);
            FacetCertification out;
            out.stopped = stopped;
            out.sampled = stride > 1;
            for (std::size_t slice = 0; slice < threads; ++slice)
            {
                Tally &t = tallies[slice];
                out.facets += facets[slice];
                out.certified += t.certified;
                out.freeFacets += t.freeFacets;
                out.uncertified += t.uncertified;
                out.pieces += t.pieces;
                out.piecesOutsideLimits += t.outside;
                out.deepest = std::max(out.deepest, t.deepest);
                for (Eigen::VectorXd &q : t.freeExamples)
                    if (out.freeExamples.size() < options.examples)
                        out.freeExamples.push_back(std::move(q));
                for (Eigen::VectorXd &q : t.uncertifiedExamples)
                    if (out.uncertifiedExamples.size() < options.examples)
                        out.uncertifiedExamples.push_back(std::move(q));
            }
            if (!out.stopped && out.freeFacets == 0 && out.uncertified > 0 && out.uncertified <= options.retryFacets)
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
          << c.deepest << ")";
        return s.str();
    }
}  // namespace ompl_infeas::proof
