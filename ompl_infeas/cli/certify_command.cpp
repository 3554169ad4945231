// ompl_infeas certify: a saved proof brought to level certified where it can be, by tracing its
// own function at shifted levels (docs/planner.md, "Shifted levels"), then with local patches at
// the refused levels' failures (proof/level_patches.h), as the planner does after a refusal.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "commands.h"
#include "usage.h"
#include "ompl_infeas/core/parse_number.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/cuda/facet_certifier.h"
#include "ompl_infeas/planner/level_search.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/level_patches.h"
#include "ompl_infeas/proof/patch_probe.h"
#include "ompl_infeas/proof/patch_rounds.h"
#include "ompl_infeas/proof/level_retrace.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/proof/proof_input.h"
#include "ompl_infeas/scene/scene_checker.h"

namespace ompl_infeas::cli
{
    namespace
    {
        /// A count option's value: an integer in [0, most], or false.
        bool countOption(const std::string &text, long most, int &out)
        {
            long n = 0;
            if (!parseWhole(text, n) || n < 0 || n > most)
                return false;
            out = static_cast<int>(n);
            return true;
        }
    }  // namespace

    int certify(const std::vector<std::string> &args)
    {
        std::vector<std::string> files;
        int levels = 3, patchRounds = 0;
        int retryFacets = static_cast<int>(proof::CertificationOptions{}.retryFacets);
        double patchWidth = 3.0, patchStep = 1.5, finer = 1.0;
        std::string patchTarget = "value", backend = "auto", refusedFile;
        manifold::PatchShape patchShape = manifold::PatchShape::Gaussian;
        for (std::size_t a = 0; a < args.size(); ++a)
        {
            if (args[a] == "--levels" || args[a] == "--patches" || args[a] == "--patch-width" ||
                args[a] == "--patch-step" || args[a] == "--patch-target" || args[a] == "--patch-shape" ||
                args[a] == "--finer" || args[a] == "--backend" || args[a] == "--retry-facets" ||
                args[a] == "--refused")
            {
                const std::string option = args[a];
                if (a + 1 >= args.size())
                    return badInput("certify", option + " needs a value", kCertifyUsage);
                const std::string &value = args[++a];
                if (option == "--levels" && !countOption(value, 16, levels))
                    return badInput("certify", "--levels must be an integer 0-16, got '" + value + "'", kCertifyUsage);
                if (option == "--patches" && !countOption(value, 64, patchRounds))
                    return badInput("certify", "--patches must be an integer 0-64, got '" + value + "'",
                                    kCertifyUsage);
                if (option == "--patch-width" &&
                    (!parseWhole(value, patchWidth) || !(patchWidth >= 0.5) || !(patchWidth <= 100.0)))
                    return badInput("certify", "--patch-width must be a number 0.5-100, got '" + value + "'",
                                    kCertifyUsage);
                if (option == "--patch-step" &&
                    (!parseWhole(value, patchStep) || !(patchStep >= 0.1) || !(patchStep <= 10.0)))
                    return badInput("certify", "--patch-step must be a number 0.1-10, got '" + value + "'",
                                    kCertifyUsage);
                if (option == "--patch-target")
                {
                    if (value != "value" && value != "probe")
                        return badInput("certify", "--patch-target must be 'value' or 'probe', got '" + value + "'",
                                        kCertifyUsage);
                    patchTarget = value;
                }
                if (option == "--patch-shape")
                {
                    const std::optional<manifold::PatchShape> shape = manifold::patchShapeNamed(value);
                    if (!shape)
                        return badInput("certify", "--patch-shape must be 'gaussian' or 'wendland', got '" + value + "'",
                                        kCertifyUsage);
                    patchShape = *shape;
                }
                if (option == "--backend")
                {
                    if (value != "auto" && value != "cpu" && value != "cuda")
                        return badInput("certify", "--backend must be auto, cpu or cuda, got '" + value + "'",
                                        kCertifyUsage);
                    backend = value;
                }
                if (option == "--refused")
                {
                    if (value.empty())
                        return badInput("certify", "--refused needs a file name", kCertifyUsage);
                    refusedFile = value;
                }
                if (option == "--retry-facets" &&
                    !countOption(value, static_cast<long>(proof::kMostRetryFacets), retryFacets))
                    return badInput("certify",
                                    "--retry-facets must be an integer 0-" + std::to_string(proof::kMostRetryFacets) +
                                        " (verify retries no more), got '" + value + "'",
                                    kCertifyUsage);
                if (option == "--finer" && (!parseWhole(value, finer) || !(finer >= 1.0) || !(finer <= 4.0)))
                    return badInput("certify", "--finer must be a number 1-4, got '" + value + "'", kCertifyUsage);
            }
            else if (!args[a].empty() && args[a][0] == '-')
                return badInput("certify", "unknown option '" + args[a] + "'", kCertifyUsage);
            else
                files.push_back(args[a]);
        }
        if (files.size() != 3)
            return badInput("certify", "needs SCENE, PROOF and OUT", kCertifyUsage);
        // The facets are examined on the GPU first where one is used: the same verdicts
        // (docs/gpu.md, "Facet certification on the GPU"). Tracing stays on the CPU.
        const bool onDevice = backend != "cpu" && cuda::available();
        if (backend == "cuda" && !onDevice)
            return badInput("certify", "--backend cuda: no usable CUDA device (" + cuda::queryDevices().whyNone + ")",
                            kCertifyUsage);
        try
        {
            const proof::ProofInput in = proof::loadProofInput(files[0], files[1]);
            if (!in.sameProblem)
            {
                std::printf("%s: its start or goal is not the scene's\nnot certified\n", files[1].c_str());
                return 1;
            }
            // Patches of one function share a shape (manifold::RbfFunction::withPatches): say so
            // now, not after the first certification (minutes on a 6-D proof).
            const manifold::RbfFunction given = in.proof.function();
            if (patchRounds > 0 && given.patchCount() > 0 && given.patchShape() != patchShape)
                return badInput("certify",
                                files[1] + ": its function already has " + std::to_string(given.patchCount()) +
                                    " patches of shape " + manifold::patchShapeName(given.patchShape()) +
                                    "; --patch-shape " + manifold::patchShapeName(patchShape) + " cannot add to them",
                                kCertifyUsage);
            for (const std::string &reason : in.held.notInert)
                std::printf("%s: %s\n", files[1].c_str(), reason.c_str());
            if (!in.held.notInert.empty())
            {
                std::printf("not certified\n");
                return 1;
            }
            // Every level and patch below is traced on the lattice certified: the finer one if asked.
            std::optional<proof::InfeasibilityProof> refined;
            if (finer != 1.0)
            {
                refined = proof::traceOnFinerLattice(in.proof, finer);
                std::printf("traced on a lattice %.4g times finer: lambda %.6g\n", finer, refined->lambda);
            }
            const proof::InfeasibilityProof &original = refined ? *refined : in.proof;
            const scene::SceneChecker checker(in.held.scene);
            const auto validity = [&checker](const double *q) { return !checker.collides(q); };
            proof::CertificationOptions options;
            if (onDevice)
            {
                options.edgeExaminer = cuda::deviceEdgeExaminer(0);
                options.batchExaminer = cuda::deviceFacetExaminer(0);
                std::printf("facets examined on CUDA device 0 first\n");
            }
            const proof::CertificationModel model = proof::certificationModel(*in.held.scene);
            // Enough failures to say which side they are on; more only cost time. Without shifted
            // levels to decide on, M = 0's failures are the first patch round's, all of which it
            // wants, as each round does (below); and a complete examination gets the retry
            // (retryFacets). So a surface kept by --refused goes on as it would have.
            constexpr std::size_t sideFailures = 256, roundFailures = 2000;
            options.maxFailures = levels == 0 && patchRounds > 0 ? roundFailures : sideFailures;
            options.examples = options.maxFailures;
            options.retryFacets = static_cast<std::size_t>(retryFacets);
            // A refused surface: its function, certification's failures (the function's value at
            // each) and the certification. Patches start from these.
            struct Refusal
            {
                std::string what;
                proof::PatchStart start;
            };
            // Each step's line ends with its wall time since the step before's line: its
            // tracing, its vertices and its facets (what a device call must fit).
            auto stepStart = std::chrono::steady_clock::now();
            const auto stepSeconds = [&stepStart]() {
                const auto now = std::chrono::steady_clock::now();
                const double seconds = std::chrono::duration<double>(now - stepStart).count();
                stepStart = now;
                return seconds;
            };
            // With --refused, the refused surface that left the least to mend (proof::fewerFailures):
            // a later run starts from it instead of tracing and certifying its way there again (on
            // the Schunk key, hours of the CPU). Written each time a step does better, through a
            // file beside it and a rename, so that a run cut short keeps its best so far whole.
            struct BestRefusal
            {
                std::string what;
                proof::FacetCertification certification;
            };
            std::optional<BestRefusal> best;
            const auto keepRefused = [&](const proof::InfeasibilityProof &p) {
                const std::string partial = refusedFile + ".partial";
                proof::saveProof(p, partial);
                if (std::rename(partial.c_str(), refusedFile.c_str()) != 0)
                    throw std::runtime_error(refusedFile + ": cannot replace it with " + partial);
            };
            const auto notCertified = [&]() {
                std::printf("not certified\n");
                if (!refusedFile.empty() && best)
                    std::printf("refused surface (%s: %s) written to %s\n", best->what.c_str(),
                                proof::describe(best->certification).c_str(), refusedFile.c_str());
                return 1;
            };
            // The vertices first (and closure, parity, the start and goal): a level that meets
            // free space went too far, and an invalid proof is not certified at any level.
            // Returns the certification when the vertices hold.
            auto examine = [&](const proof::InfeasibilityProof &p, const std::string &what,
                               std::size_t &freeVertices) -> std::optional<proof::FacetCertification> {
                const proof::ProofVerdict vertices = proof::verifyProof(p, validity);
                freeVertices = p.edges.size() - vertices.pointsInvalid;
                std::printf("%s: %zu edges, %zu free vertices", what.c_str(), p.edges.size(), freeVertices);
                if (!vertices.valid)
                {
                    std::printf("; not valid at level vertices [%.1f s]\n", stepSeconds());
                    return std::nullopt;
                }
                std::fflush(stdout);  // a 6-D certification takes minutes: say where it is
                proof::FacetCertification c = proof::certifyFacets(p, model, options);
                std::printf("; %s [%.1f s]\n", proof::describe(c).c_str(), stepSeconds());
                std::fflush(stdout);
                if (!refusedFile.empty() && !c.complete() && (!best || proof::fewerFailures(c, best->certification)))
                {
                    keepRefused(p);
                    best = BestRefusal{what, c};
                }
                return c;
            };
            auto save = [&](proof::InfeasibilityProof p) {
                p.level = "certified";
                proof::saveProof(p, files[2]);
                std::printf("certified: written to %s\n", files[2].c_str());
                return 0;
            };
            // The failures a patch round goes to, with the probed targets when asked for (read
            // only by patches, so not probed without patch rounds).
            const proof::ProbeOptions probing = proof::probeOptionsFor(original.lambda, patchWidth);
            const auto sitesOf = [&](const proof::InfeasibilityProof &traced, const proof::FacetCertification &c) {
                proof::PatchSites sites = proof::patchSites(traced, c);
                if (patchTarget == "probe" && patchRounds > 0)
                    proof::probePatchTargets(
                        sites, traced.function(),
                        [&](const Eigen::VectorXd &u) { return checker.collides(traced.toConfiguration(u.data()).data()); },
                        probing);
                return sites;
            };
            char what[64];
            // The free vertices of a surface that met free space at a few (proof::mostPulledBackVertices),
            // each asking for \p change: where patches pull a shifted level back, or a patch
            // round steps back (proof::runPatchRounds, its own changes).
            const auto freeSites = [&](const proof::InfeasibilityProof &traced, std::size_t freeVertices,
                                       double change) -> std::optional<proof::PatchSites> {
                if (freeVertices == 0 || freeVertices > proof::mostPulledBackVertices)
                    return std::nullopt;
                return proof::freeVertexSites(traced, validity, change, proof::mostPulledBackVertices);
            };
            detail::LevelSearch search;
            std::vector<Refusal> refused;
            // Shifted levels that met free space at a few vertices (proof::runPullBackRounds).
            std::vector<proof::Overshoot> overshot;
            proof::InfeasibilityProof p = original;
            for (int level = 0;; ++level)
            {
                std::snprintf(what, sizeof what, "level M = %.4g", level == 0 ? 0.0 : -search.shift());
                std::size_t freeVertices = 0;
                const std::optional<proof::FacetCertification> c = examine(p, what, freeVertices);
                if (c && c->complete())
                    return save(p);
                if (!c && level == 0)
                    return notCertified();
                if (c)
                    refused.push_back(Refusal{what, {p.function(), sitesOf(p, *c), *c}});
                else if (patchRounds > 0 && search.shift() != 0.0)
                {
                    // A shifted level may be pulled back by patches of minus its shift; M = 0 may not.
                    if (std::optional<proof::PatchSites> sites = freeSites(p, freeVertices, -search.shift()))
                        overshot.push_back(proof::Overshoot{p.function(), std::move(*sites), search.shift()});
                }
                // The level search decides on the function's values at the failures just kept.
                const bool another =
                    c ? search.refused(refused.back().start.sites.values) : freeVertices && search.tooFar();
                if (!another || level >= levels)
                    break;
                p = proof::traceShiftedLevel(original, search.shift());
            }
            proof::PatchOptions patching;
            patching.halfWidth = patchWidth * original.lambda;
            patching.step = patchStep;
            patching.shape = patchShape;
            // A patch mends only the failures it is placed at: each round wants all of them.
            options.maxFailures = roundFailures;
            options.examples = options.maxFailures;
            // Patches that move the surface into free space at a few vertices went too far there:
            // the rounds step back halfway there (proof/patch_rounds.h); while a shifted level is
            // pulled back, the way is back to M = 0.
            double pulledShift = 0.0;  // the shift of the level being pulled back (0: none)
            const auto traceRound = [&](const manifold::RbfFunction &patched, int round) -> proof::PatchRoundResult {
                p = proof::traceFunction(original, patched);
                std::snprintf(what, sizeof what, "patch round %d (%d patches)", round, patched.patchCount());
                std::size_t freeVertices = 0;
                std::optional<proof::FacetCertification> c = examine(p, what, freeVertices);
                if (!c)
                    return {false, std::nullopt, freeSites(p, freeVertices, -pulledShift)};
                if (c->complete())
                    return {true, std::nullopt};
                proof::PatchSites sites = sitesOf(p, *c);
                return {false, proof::PatchStart{patched, std::move(sites), std::move(*c)}};
            };
            // Each refused level in turn, the one that left the least to mend first (proof::patchFromEach).
            const auto begin = [](const Refusal &r) {
                std::printf("patching from %s\n", r.what.c_str());
                return true;
            };
            if (proof::patchFromEach(refused, patchRounds, patching, begin, traceRound) >= 0)
                return save(p);
            // Then each shifted level that met free space at a few vertices, the fewest first:
            // patches at those vertices take it back toward M = 0 there, round after round while
            // each round leaves fewer free vertices; a round refused for its facets goes on with
            // patches at its failures, as above.
            const auto beginPullBack = [&](const proof::Overshoot &o) {
                std::printf("pulling back level M = %.4g at its %zu free vertices\n", -o.shift, o.sites.points.size());
                pulledShift = o.shift;
                return true;
            };
            if (proof::pullBackEach(overshot, patchRounds, patching, beginPullBack, traceRound) >= 0)
                return save(p);
            return notCertified();
        }
        catch (const std::exception &e)
        {
            std::cerr << "ompl_infeas certify: " << e.what() << "\n";
            return kBadInput;
        }
    }
}  // namespace ompl_infeas::cli
