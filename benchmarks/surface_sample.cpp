// A Monte Carlo check of a proof's surface, independent of facet certification's bounds: random
// points on facets (convex combinations of a facet's surface points, with exponential weights),
// each checked with the scene's collision test. A collision-free point inside the joint limits
// is a hole in the proof whatever its level. Exits 1 when it finds one.
//   surface_sample [--edges K] [--per-facet P] [--seed S] [--certified] SCENE PROOF
//     K random traced edges (default 20000; 0 or more than the proof has: all, each once) and P
//     points on each facet they own (default 10). --certified: certify the facets owned by every
//     (edges / K)-th traced edge instead (certifyFacets' defaults, one thread) and sample only the
//     facets it certified: a free point there would be a wrong certificate.
//   surface_sample --quick     the saved point-robot proof: its two corner facets are known free
//                              and must be found; none may be found on the facets certified
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_main.h"
#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/proof/proof_input.h"
#include "ompl_infeas/proof/surface_facets.h"
#include "ompl_infeas/scene/scene_checker.h"

using namespace ompl_infeas;

namespace
{
    struct Tally
    {
        std::size_t facets{0}, points{0}, outside{0}, free{0};
        std::vector<Eigen::VectorXd> examples;
    };

    // P random points on the facet inside one simplex, checked.
    template <int N>
    class FacetSampler
    {
    public:
        FacetSampler(const proof::InfeasibilityProof &p, const scene::Scene &scene, int perFacet, unsigned seed)
          : p_(p), scene_(scene), checker_(std::make_shared<const scene::Scene>(scene)), perFacet_(perFacet), rng_(seed)
        {
        }

        void sample(const proof::SimplexValues<N> &simplex, Tally &t)
        {
            double points[proof::kMaxSurfacePoints<N>][N];
            const int n = proof::surfacePoints<N>(simplex, points);
            if (n == 0)
                return;
            ++t.facets;
            for (int r = 0; r < perFacet_; ++r)
            {
                double w[proof::kMaxSurfacePoints<N>], total = 0.0, y[N] = {};
                for (int v = 0; v < n; ++v)
                    total += (w[v] = weight_(rng_));
                for (int v = 0; v < n; ++v)
                    for (int d = 0; d < N; ++d)
                        y[d] += w[v] / total * points[v][d];
                const Eigen::VectorXd q = p_.toConfiguration(y);
                ++t.points;
                bool inside = true;
                for (int d = 0; d < N; ++d)
                    inside = inside && q(d) >= scene_.robot.lower[d] && q(d) <= scene_.robot.upper[d];
                if (!inside)
                    ++t.outside;
                else if (!checker_.collides(q.data()) && ++t.free <= 3)
                    t.examples.push_back(q);
            }
        }

        std::mt19937_64 &rng()
        {
            return rng_;
        }

    private:
        const proof::InfeasibilityProof &p_;
        const scene::Scene &scene_;
        const scene::SceneChecker checker_;
        const int perFacet_;
        std::mt19937_64 rng_;
        std::exponential_distribution<double> weight_{1.0};
    };

    template <int N>
    Tally sampleAll(const proof::InfeasibilityProof &p, const scene::Scene &scene, std::size_t edges, int perFacet,
                    unsigned seed)
    {
        const manifold::RbfFunction f = p.function();
        const coxeter::LatticeMap<N> map = p.triangulation().latticeMap<N>();
        proof::SurfaceFacets<N> facets(p, f, map);
        FacetSampler<N> sampler(p, scene, perFacet, seed);
        std::uniform_int_distribution<std::size_t> pick(0, p.edges.size() - 1);
        Tally t;
        const bool all = edges == 0 || edges >= p.edges.size();  // then each facet once
        const std::size_t count = all ? p.edges.size() : edges;
        for (std::size_t i = 0; i < count; ++i)
            facets.forEachOwned(all ? i : pick(sampler.rng()),
                                [&](const proof::SimplexValues<N> &simplex) { sampler.sample(simplex, t); });
        return t;
    }

    template <int N>
    Tally sampleCertified(const proof::InfeasibilityProof &p, const scene::Scene &scene,
                          const proof::CertificationModel &model, std::size_t edges, int perFacet, unsigned seed,
                          proof::FacetCertification &c)
    {
        FacetSampler<N> sampler(p, scene, perFacet, seed);
        Tally t;
        proof::CertificationOptions options;
        options.threads = 1;  // onFacet then runs on one thread
        options.edgeStride = edges == 0 ? 1 : std::max<std::size_t>(1, p.edges.size() / edges);
        options.onFacet = [&](const double *vertices, const double *values, int, bool certified) {
            if (!certified)
                return;
            proof::SimplexValues<N> simplex;
            std::copy(vertices, vertices + (N + 1) * N, &simplex.x[0][0]);
            std::copy(values, values + N + 1, simplex.f);
            sampler.sample(simplex, t);
        };
        c = proof::certifyFacets(p, model, options);
        return t;
    }

    void print(const scene::Scene &scene, const char *what, const Tally &t, double seconds)
    {
        std::printf("%s: %s %zu facets, %zu points, %zu beyond the joint limits, %zu collision-free (%.2f s)\n",
                    scene.name.c_str(), what, t.facets, t.points, t.outside, t.free, seconds);
        for (const Eigen::VectorXd &q : t.examples)
        {
            std::printf("  free:");
            for (Eigen::Index d = 0; d < q.size(); ++d)
                std::printf(" %.9g", q(d));
            std::printf("\n");
        }
    }
}  // namespace

static int run(std::vector<std::string> args);

int main(int argc, char **argv)
{
    return bench_main::reportingErrors("surface_sample", argc, argv, run);
}

static int run(std::vector<std::string> args)
{
    std::size_t edges = 20000;
    int perFacet = 10;
    unsigned seed = 1;
    bool certifiedOnly = false;
    while (!args.empty())
    {
        if (args[0] == "--certified")
        {
            certifiedOnly = true;
            args.erase(args.begin());
            continue;
        }
        if (args[0] != "--edges" && args[0] != "--per-facet" && args[0] != "--seed")
            break;
        if (args.size() < 2)
            throw std::invalid_argument(args[0] + " expects a value");
        if (args[0] == "--edges")
            edges = static_cast<std::size_t>(bench_main::wholeNumber(args[0], args[1], 1));
        else if (args[0] == "--per-facet")
            perFacet = static_cast<int>(bench_main::wholeNumber(args[0], args[1], 1));
        else
            seed = static_cast<unsigned>(bench_main::wholeNumber(args[0], args[1], 0));
        args.erase(args.begin(), args.begin() + 2);
    }
    const char *usage = "surface_sample [--edges K] [--per-facet P] [--seed S] [--certified] SCENE PROOF | --quick";
    const bool quick = args.size() == 1 && args[0] == "--quick";
    if (quick)
        args = {OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml", OMPL_INFEAS_TEST_PROOF};
    bench_main::noOptionsLeft(args, usage);
    if (args.size() != 2)
        throw std::invalid_argument(std::string("expected a scene and a proof; usage: ") + usage);
    // A proof that holds joints is one of the other joints' problem (docs/soundness.md).
    const proof::ProofInput in = proof::loadProofInput(args[0], args[1]);
    proof::requireInertHeldJoints(in, args[0]);
    const proof::InfeasibilityProof &p = in.proof;
    const scene::Scene &scene = *in.held.scene;
    const proof::CertificationModel model = proof::certificationModel(scene);
    auto timed = [](auto &&f) {
        const auto start = std::chrono::steady_clock::now();
        auto result = f();
        return std::make_pair(result,
                              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    };
    Tally all, certified;
    if (!certifiedOnly || quick)
    {
        const auto [t, seconds] = timed([&] {
            return coxeter::dispatchDimension(
                p.dimension, [&](auto n) { return sampleAll<decltype(n)::value>(p, scene, edges, perFacet, seed); });
        });
        all = t;
        print(scene, "all", all, seconds);
    }
    if (certifiedOnly || quick)
    {
        proof::FacetCertification c;
        const auto [t, seconds] = timed([&] {
            return coxeter::dispatchDimension(p.dimension, [&](auto n) {
                return sampleCertified<decltype(n)::value>(p, scene, model, edges, perFacet, seed, c);
            });
        });
        certified = t;
        std::printf("%s: certification of the sample: %s\n", scene.name.c_str(), proof::describe(c).c_str());
        print(scene, "certified", certified, seconds);
    }
    if (quick)
        return all.free > 0 && certified.facets > 0 && certified.free == 0 ? 0 : 1;
    return all.free + certified.free == 0 ? 0 : 1;
}
