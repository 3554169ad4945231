// The cost of certification beside the plain proof check (certified-proofs issue): for each
// SCENE PROOF pair, verifyProof at level vertices and certifyFacets, timed side by side in one
// run (median of 3 after a warm-up; large proofs once), on all threads or --threads N. Each
// proof is certified four ways: with the configuration-independent sphere speed bounds alone
// ("global"), with the speeds at each witness too ("local"), with the first-order test on top
// ("first order", trying a piece's vertices as witnesses before bisecting it), and with several
// pairs at once and no vertex witnesses before bisection ("several pairs", certifyFacets'
// default); --default-only runs only the last, --modes a comma-separated list of them
// (global,local,first,several).
// --edge-sample K examines only the facets that every K-th traced edge owns
// (CertificationOptions::edgeStride): a sample of the surface, for comparing settings quickly on
// proofs whose full certification takes minutes.
// --gpu also certifies with the CUDA backend's examiners (cuda::DeviceFacetCertifier: whole
// edges; facet batches only where the edge examiner cannot be made) in the default mode, right
// after the CPU's row of that mode, and says whether every count matches and the ratio of the
// two times (the same threads, the same run).
// --host-examiner does the same with the device's examination run on the host
// (proof::hostEdgeExaminer, the kernel's code) by one worker, so that every edge goes through it:
// no device needed. Its time means little, but the facets it certifies are those the device
// would, so it says without a GPU how many the device hands back to the CPU (an edge with a facet
// that is free, without a witness or deeper than the device's fixed stack of pieces).
//   certify_bench [--threads N] [--max-failures N] [--max-pieces N] [--max-depth N] [--default-only]
//                 [--modes LIST] [--edge-sample K] [--gpu | --host-examiner] SCENE PROOF [SCENE PROOF ...]
//   certify_bench --quick     the saved point-robot proof (ctest smoke run)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_main.h"
#include "bench_timing.h"
#include "ompl_infeas/cuda/facet_certifier.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/proof/proof_input.h"
#include "ompl_infeas/scene/scene_checker.h"

using namespace ompl_infeas;

static int run(std::vector<std::string> args);

// Every count of two certifications of one proof (their examples aside).
static bool sameCounts(const proof::FacetCertification &a, const proof::FacetCertification &b)
{
    return a.facets == b.facets && a.certified == b.certified && a.freeFacets == b.freeFacets &&
           a.uncertified == b.uncertified && a.pieces == b.pieces && a.piecesOutsideLimits == b.piecesOutsideLimits &&
           a.deepest == b.deepest;
}

int main(int argc, char **argv)
{
    return bench_main::reportingErrors("certify_bench", argc, argv, run);
}

static int run(std::vector<std::string> args)
{
    unsigned threads = 0;
    std::size_t maxFailures = 0, maxPieces = proof::CertificationOptions{}.maxPiecesPerFacet;
    int maxDepth = proof::CertificationOptions{}.maxDepth;
    std::size_t edgeSample = 1;
    std::string modes = "global,local,first,several";
    bool gpu = false, hostExaminer = false;
    while (!args.empty())
    {
        if (args[0] == "--gpu" || args[0] == "--host-examiner")
        {
            (args[0] == "--gpu" ? gpu : hostExaminer) = true;
            args.erase(args.begin());
            continue;
        }
        if (args[0] == "--default-only")
        {
            modes = "several";  // only certifyFacets' default (large proofs)
            args.erase(args.begin());
            continue;
        }
        if (args.size() < 2 || (args[0] != "--threads" && args[0] != "--max-failures" && args[0] != "--max-pieces" &&
                                args[0] != "--max-depth" && args[0] != "--edge-sample" && args[0] != "--modes"))
            break;
        const long value = args[0] != "--modes" ? bench_main::wholeNumber(args[0], args[1], 0) : 0;
        if (args[0] == "--modes")
            modes = args[1];
        else if (args[0] == "--threads")
            threads = static_cast<unsigned>(value);
        else if (args[0] == "--max-failures")
            maxFailures = static_cast<std::size_t>(value);
        else if (args[0] == "--max-depth")
            maxDepth = static_cast<int>(value);
        else if (args[0] == "--edge-sample")
            edgeSample = std::max<std::size_t>(1, static_cast<std::size_t>(value));
        else
            maxPieces = static_cast<std::size_t>(value);
        args.erase(args.begin(), args.begin() + 2);
    }
    if (args.size() == 1 && args[0] == "--quick")
        args = {OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml", OMPL_INFEAS_TEST_PROOF};
    const char *usage = "certify_bench [--threads N] [--max-failures N] [--max-pieces N] [--max-depth N] "
                        "[--default-only] [--modes LIST] [--edge-sample K] [--gpu | --host-examiner] SCENE PROOF [SCENE PROOF ...] | "
                        "--quick";
    bench_main::noOptionsLeft(args, usage);
    if (args.empty() || args.size() % 2 != 0)
        throw std::invalid_argument(std::string("expected pairs of a scene and a proof; usage: ") + usage);
    std::printf("| scene | bounds | edges | facets examined | certified | free | no witness | pieces | depth | level | "
                "verify (vertices) s | certify s | certify / verify |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (std::size_t a = 0; a < args.size(); a += 2)
    {
        // The plain check times level vertices, whatever level the file claims.
        // A proof that holds joints is one of the other joints' problem (docs/soundness.md).
        proof::ProofInput in = proof::loadProofInput(args[a], args[a + 1]);
        proof::requireInertHeldJoints(in, args[a]);
        proof::InfeasibilityProof &p = in.proof;
        const std::shared_ptr<const scene::Scene> &scene = in.held.scene;
        p.level = "vertices";
        const scene::SceneChecker checker(scene);
        const proof::CertificationModel model = proof::certificationModel(*scene);
        proof::CertificationOptions options;
        options.threads = threads;
        options.maxFailures = maxFailures;
        options.maxPiecesPerFacet = maxPieces;
        options.maxDepth = maxDepth;
        options.edgeStride = edgeSample;
        const int repeats = p.edges.size() > 200000 ? 0 : 3;  // 0: one timed run, no warm-up
        auto timed = [&](auto &&f) {
            if (repeats > 0)
                return bench_timing::medianSeconds(repeats, f);
            const auto start = std::chrono::steady_clock::now();
            f();
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        };
        proof::ProofVerdict verdict;
        const double verifySeconds = timed([&] {
            verdict = proof::verifyProof(p, [&checker](const double *q) { return !checker.collides(q); });
        });
        for (const char *bounds : {"global", "local", "first order", "several pairs"})
        {
            const std::string mode = bounds;
            if (("," + modes + ",").find("," + mode.substr(0, mode.find(' ')) + ",") == std::string::npos)
                continue;
            options.localBounds = mode != "global";
            options.firstOrder = mode == "first order" || mode == "several pairs";
            options.multiPair = mode == "several pairs";
            options.vertexWitnessesFirst = mode != "several pairs";
            proof::FacetCertification c;
            const double certifySeconds = timed([&] { c = proof::certifyFacets(p, model, options); });
            const char *level = !verdict.valid ? "none" : c.complete() ? "certified" : "vertices";
            std::printf("| %s | %s | %zu | %zu%s | %zu | %zu | %zu | %zu | %d | %s | %.3f | %.3f | %.1fx |\n",
                        scene->name.c_str(), bounds, p.edges.size(), c.facets,
                        c.stopped ? " (stopped)" : c.sampled ? " (sample)" : "", c.certified, c.freeFacets, c.uncertified, c.pieces, c.deepest,
                        level, verifySeconds, certifySeconds, certifySeconds / std::max(verifySeconds, 1e-9));
            std::fflush(stdout);
            if (hostExaminer && mode == "several pairs")
            {
                // One worker, so that every run goes through the examiner: its share is the device's.
                proof::CertificationOptions onHost = options;
                onHost.threads = 1;
                onHost.edgeExaminer = [](const proof::CertificationTables &tables, const proof::SurfaceTables &surface) {
                    return proof::hostEdgeExaminer(tables, surface, 1);
                };
                proof::FacetCertification h;
                const double hostSeconds = timed([&] { h = proof::certifyFacets(p, model, onHost); });
                const bool same = sameCounts(h, c);
                std::printf("host examiner (the device's code) on %s: %s the CPU's counts; of %zu certified facets "
                            "it certified %zu (%.4f%%), the CPU's walk the rest; %.3f s\n",
                            scene->name.c_str(), same ? "the same as" : "DIFFERENT FROM", h.certified,
                            h.facetsOnDevice, 100.0 * static_cast<double>(h.facetsOnDevice) /
                                                  static_cast<double>(std::max<std::size_t>(1, h.certified)),
                            hostSeconds);
                std::fflush(stdout);
                if (!same)
                    return 1;
            }
            if (!gpu || mode != "several pairs")
                continue;
            proof::CertificationOptions onDevice = options;
            std::shared_ptr<cuda::DeviceFacetCertifier> certifier;  // kept, for its kernel time
            onDevice.batchExaminer = [&certifier](const proof::CertificationTables &tables) -> proof::FacetBatchExaminer {
                certifier = std::make_shared<cuda::DeviceFacetCertifier>(tables);
                auto held = certifier;
                return [held](const double *simplices, std::size_t count, proof::FacetPrecheck *out) {
                    held->examine(simplices, count, out);
                };
            };
            onDevice.edgeExaminer = [&certifier](const proof::CertificationTables &tables,
                                                 const proof::SurfaceTables &surface) -> proof::EdgeBatchExaminer {
                // One certifier for the edges and the facets they hand back: one kernel time.
                if (!certifier)
                    certifier = std::make_shared<cuda::DeviceFacetCertifier>(tables);
                certifier->attachSurface(surface);
                auto held = certifier;
                return [held](std::size_t first, std::size_t count, std::size_t stride, proof::EdgePrecheck *out) {
                    held->examineEdges(first, count, stride, out);
                };
            };
            proof::FacetCertification g;
            const double gpuSeconds = timed([&] { g = proof::certifyFacets(p, model, onDevice); });
            if (!certifier)
                throw std::runtime_error("--gpu: no CUDA device could examine the facets");
            const bool same = sameCounts(g, c);
            std::printf("| %s | several pairs, GPU examiner | %zu | %zu | %zu | %zu | %zu | %zu | %d | %s | %.3f | %.3f "
                        "| %.1fx |\n",
                        scene->name.c_str(), p.edges.size(), g.facets, g.certified, g.freeFacets, g.uncertified,
                        g.pieces, g.deepest, !verdict.valid ? "none" : g.complete() ? "certified" : "vertices",
                        verifySeconds, gpuSeconds, gpuSeconds / std::max(verifySeconds, 1e-9));
            std::printf("GPU examiner on %s: %s the CPU's counts; CPU %.3f s / GPU %.3f s = %.2fx (kernels %.3f s of "
                        "the last run; %zu of its %zu certified facets certified on the device)\n",
                        scene->name.c_str(), same ? "the same as" : "DIFFERENT FROM", certifySeconds, gpuSeconds,
                        certifySeconds / std::max(gpuSeconds, 1e-9), certifier->kernelMilliseconds() / 1000.0,
                        g.facetsOnDevice, g.certified);
            std::fflush(stdout);
            if (!same)
                return 1;
        }
        if (!verdict.valid)
            return 1;
    }
    return 0;
}
