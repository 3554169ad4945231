// Where a proof's certification fails, and what tracing a shifted level of its function does
// (the planner's level_retraces, planner/level_search.h). For SCENE PROOF:
//   1. certifies the proof (a sample with --edge-sample K) and reports, of its failures (free
//      facet points, centroids of pieces without a witness), on which side of the surface they
//      lie (the sign of the proof's function there), and, for each free facet point, whether the
//      function's zero set next to it (Newton steps along the gradient) collides: if it does,
//      the facet is a chord that cuts free space the smooth surface does not reach;
//   2. traces each level M = -s given (or, without any, the ones LevelSearch proposes from the
//      failures, up to three) on the proof's lattice from the proof's points moved onto it,
//      checks its vertices and its separation, and certifies it the same way.
// Not a timing benchmark: trace and certification seconds are reported beside the counts.
//   level_shift [--threads N] [--edge-sample K] [--max-failures N] [--save FILE] SCENE PROOF [SHIFT ...]
// --save writes the first traced level's proof (level vertices; `ompl_infeas verify` certifies it).
//   level_shift --quick   a saved point-robot proof refused for one chord (tests/data, from
//                         `prove scenes/point2d_enclosed_goal.yaml --seed 5` at level vertices,
//                         2026-12-18): exit 1 unless its first proposed level verifies as certified
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_main.h"
#include "ompl_infeas/core/parse_number.h"
#include "ompl_infeas/planner/level_search.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/level_retrace.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/proof/proof_input.h"
#include "ompl_infeas/scene/scene_checker.h"

using namespace ompl_infeas;

namespace
{
    double secondsSince(std::chrono::steady_clock::time_point start)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    struct Failures
    {
        std::vector<double> values;  // the proof's function at each failure
        int inside{0}, outside{0};   // M > 0, M < 0
        int chords{0}, surface{0};   // free facet points whose zero set next to them collides / is free
    };

    Failures failuresOf(const proof::InfeasibilityProof &p, const proof::FacetCertification &c,
                        const scene::SceneChecker &checker)
    {
        Failures f;
        f.values = proof::failureValues(p, c);
        for (const double v : f.values)
            (v > 0.0 ? f.inside : f.outside)++;
        const manifold::RbfFunction function = p.function();
        for (const Eigen::VectorXd &q : c.freeExamples)
        {
            const Eigen::VectorXd onSurface = p.toConfiguration(proof::ontoZeroSet(function, p.toUnit(q)).data());
            (checker.collides(onSurface.data()) ? f.chords : f.surface)++;
        }
        return f;
    }

    struct Options
    {
        unsigned threads{0};
        std::size_t edgeSample{1}, maxFailures{400};
    };

    proof::FacetCertification certify(const proof::InfeasibilityProof &p, const proof::CertificationModel &model,
                                      const Options &o, double &seconds)
    {
        proof::CertificationOptions options;
        options.threads = o.threads;
        options.edgeStride = o.edgeSample;
        options.maxFailures = o.maxFailures;
        options.examples = o.maxFailures;
        const auto start = std::chrono::steady_clock::now();
        proof::FacetCertification c = proof::certifyFacets(p, model, options);
        seconds = secondsSince(start);
        return c;
    }

    // The shifted level's proof, its vertices checked.
    proof::InfeasibilityProof retrace(const proof::InfeasibilityProof &original, double shift,
                                      const scene::SceneChecker &checker, unsigned threads, std::size_t &freeVertices,
                                      double &seconds)
    {
        const auto start = std::chrono::steady_clock::now();
        proof::InfeasibilityProof p = proof::traceShiftedLevel(original, shift, threads);
        seconds = secondsSince(start);
        freeVertices = 0;
        for (std::size_t e = 0; e < p.edges.size(); ++e)
            if (!checker.collides(p.toConfiguration(&p.points[e * p.dimension]).data()))
                ++freeVertices;
        return p;
    }

    void printRow(const char *what, double shift, const proof::InfeasibilityProof &p, std::size_t freeVertices,
                  const proof::FacetCertification &c, const Failures &f, double traceSeconds, double certifySeconds)
    {
        std::printf("| %s | %.4g | %zu | %zu | %d | %zu%s | %zu | %zu | %zu | %d / %d | %d / %d | %s | %.2f | %.2f |\n", what,
                    shift == 0.0 ? 0.0 : -shift, p.edges.size(), freeVertices, p.crossings, c.facets,
                    c.stopped ? " (stopped)" : c.sampled ? " (sample)" : "", c.certified, c.freeFacets, c.uncertified,
                    f.inside, f.outside, f.chords, f.surface, c.complete() ? "certified" : "no", traceSeconds,
                    certifySeconds);
        std::fflush(stdout);
    }
}  // namespace

static int run(std::vector<std::string> args);

int main(int argc, char **argv)
{
    return bench_main::reportingErrors("level_shift", argc, argv, run);
}

static int run(std::vector<std::string> args)
{
    Options o;
    bool quick = false;
    std::string save;
    while (args.size() >= 2 && (args[0] == "--threads" || args[0] == "--edge-sample" || args[0] == "--max-failures" ||
                                args[0] == "--save"))
    {
        const long value = args[0] != "--save" ? bench_main::wholeNumber(args[0], args[1], 0) : 0;
        if (args[0] == "--save")
            save = args[1];
        else if (args[0] == "--threads")
            o.threads = static_cast<unsigned>(value);
        else if (args[0] == "--edge-sample")
            o.edgeSample = std::max<std::size_t>(1, static_cast<std::size_t>(value));
        else
            o.maxFailures = static_cast<std::size_t>(value);
        args.erase(args.begin(), args.begin() + 2);
    }
    if (args.size() == 1 && args[0] == "--quick")
    {
        quick = true;
        args = {OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml", OMPL_INFEAS_TEST_PROOF};
    }
    const char *usage =
        "level_shift [--threads N] [--edge-sample K] [--max-failures N] [--save FILE] SCENE PROOF [SHIFT ...] | --quick";
    bench_main::noOptionsLeft(args, usage);
    if (args.size() < 2)
        throw std::invalid_argument(std::string("expected a scene and a proof; usage: ") + usage);
    // A proof that holds joints is one of the other joints' problem (docs/soundness.md).
    const proof::ProofInput in = proof::loadProofInput(args[0], args[1]);
    proof::requireInertHeldJoints(in, args[0]);
    const proof::InfeasibilityProof &original = in.proof;
    const scene::SceneChecker checker(in.held.scene);
    const proof::CertificationModel model = proof::certificationModel(*in.held.scene);
    std::vector<double> shifts;
    for (std::size_t a = 2; a < args.size(); ++a)
    {
        double shift = 0.0;
        if (!parseWhole(args[a], shift))
            throw std::invalid_argument("a SHIFT must be a number, got '" + args[a] + "'");
        shifts.push_back(shift);
    }

    std::printf("| surface | level M = | edges | free vertices | crossings | facets examined | certified | free | "
                "no witness | failures M > 0 / M < 0 | free points: chord / surface free | level | trace s | certify s |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    double certifySeconds = 0.0;
    const proof::FacetCertification first = certify(original, model, o, certifySeconds);
    Failures failures = failuresOf(original, first, checker);
    printRow("the proof", 0.0, original, 0, first, failures, 0.0, certifySeconds);

    detail::LevelSearch search;
    const bool proposed = shifts.empty();
    bool proposedCertified = false;
    bool another = proposed ? search.refused(failures.values) : !shifts.empty();
    for (std::size_t k = 0; another && k < (proposed ? 3 : shifts.size()); ++k)
    {
        const double shift = proposed ? search.shift() : shifts[k];
        std::size_t freeVertices = 0;
        double traceSeconds = 0.0;
        const proof::InfeasibilityProof shifted = retrace(original, shift, checker, o.threads, freeVertices, traceSeconds);
        if (k == 0 && !save.empty())
            proof::saveProof(shifted, save);
        proof::FacetCertification c;
        certifySeconds = 0.0;
        if (freeVertices == 0 && !shifted.edges.empty())
            c = certify(shifted, model, o, certifySeconds);
        failures = failuresOf(shifted, c, checker);
        printRow(proposed ? "proposed" : "given", shift, shifted, freeVertices, c, failures, traceSeconds, certifySeconds);
        if (proposed && k == 0 && freeVertices == 0 && c.complete() && shifted.crossings % 2 == 1)
            proposedCertified = proof::verifyProof(shifted, [&checker](const double *q) { return !checker.collides(q); },
                                                   model, {})
                                    .level == "certified";
        if (proposed)
            another = freeVertices > 0 ? search.tooFar() : !c.complete() && search.refused(failures.values);
    }
    if (quick && !proposedCertified)
    {
        std::fprintf(stderr, "level_shift --quick: the first proposed level of the saved proof did not verify as "
                             "certified\n");
        return 1;
    }
    return 0;
}
