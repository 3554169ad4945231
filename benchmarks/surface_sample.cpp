// A Monte Carlo check of a proof's surface, independent of facet certification's bounds: random
// points on random facets (convex combinations of a facet's surface points, with exponential
// weights), each checked with the scene's collision test. A collision-free point inside the joint
// limits is a hole in the proof whatever its level; certification must never have certified
// the facet it lies on. Exits 1 when it finds one.
//   surface_sample [--edges K] [--per-facet P] [--seed S] SCENE PROOF
//     K random traced edges (default 20000; 0 or more than the proof has: all, each once) and P
//     points on each facet they own (default 10)
//   surface_sample --quick     the saved point-robot proof, whose two corner facets are known free
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ompl_infeas/coxeter/dimension_dispatch.h"
#include "ompl_infeas/proof/proof_file.h"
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

    template <int N>
    Tally sample(const proof::InfeasibilityProof &p, const scene::Scene &scene, std::size_t edges, int perFacet,
                 unsigned seed)
    {
        const scene::SceneChecker checker(std::make_shared<const scene::Scene>(scene));
        const manifold::RbfFunction f = p.function();
        const coxeter::LatticeMap<N> map = p.triangulation().latticeMap<N>();
        proof::SurfaceFacets<N> facets(p, f, map);
        std::mt19937_64 rng(seed);
        std::uniform_int_distribution<std::size_t> pick(0, p.edges.size() - 1);
        std::exponential_distribution<double> weight(1.0);
        Tally t;
        const bool all = edges == 0 || edges >= p.edges.size();  // then each facet once
        const std::size_t count = all ? p.edges.size() : edges;
        for (std::size_t i = 0; i < count; ++i)
            facets.forEachOwned(all ? i : pick(rng), [&](const proof::SimplexValues<N> &simplex) {
                double points[proof::kMaxSurfacePoints<N>][N];
                const int n = proof::surfacePoints<N>(simplex, points);
                if (n == 0)
                    return;
                ++t.facets;
                for (int r = 0; r < perFacet; ++r)
                {
                    double w[proof::kMaxSurfacePoints<N>], total = 0.0, y[N] = {};
                    for (int v = 0; v < n; ++v)
                        total += (w[v] = weight(rng));
                    for (int v = 0; v < n; ++v)
                        for (int d = 0; d < N; ++d)
                            y[d] += w[v] / total * points[v][d];
                    const Eigen::VectorXd q = p.toConfiguration(y);
                    ++t.points;
                    bool inside = true;
                    for (int d = 0; d < N; ++d)
                        inside = inside && q(d) >= scene.robot.lower[d] && q(d) <= scene.robot.upper[d];
                    if (!inside)
                        ++t.outside;
                    else if (!checker.collides(q.data()) && ++t.free <= 3)
                        t.examples.push_back(q);
                }
            });
        return t;
    }
}  // namespace

int main(int argc, char **argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    std::size_t edges = 20000;
    int perFacet = 10;
    unsigned seed = 1;
    while (args.size() >= 2 && (args[0] == "--edges" || args[0] == "--per-facet" || args[0] == "--seed"))
    {
        if (args[0] == "--edges")
            edges = std::stoul(args[1]);
        else if (args[0] == "--per-facet")
            perFacet = std::stoi(args[1]);
        else
            seed = static_cast<unsigned>(std::stoul(args[1]));
        args.erase(args.begin(), args.begin() + 2);
    }
    const bool quick = args.size() == 1 && args[0] == "--quick";
    if (quick)
        args = {OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml", OMPL_INFEAS_TEST_PROOF};
    if (args.size() != 2)
    {
        std::fprintf(stderr, "usage: surface_sample [--edges K] [--per-facet P] [--seed S] SCENE PROOF | --quick\n");
        return 2;
    }
    try
    {
        const scene::Scene scene = scene::loadScene(args[0]);
        const proof::InfeasibilityProof p = proof::loadProof(args[1]);
        if (p.dimension != scene.dimension())
        {
            std::fprintf(stderr, "surface_sample: %s has dimension %d, the scene %s has %d\n", args[1].c_str(),
                         p.dimension, args[0].c_str(), scene.dimension());
            return 2;
        }
        const auto start = std::chrono::steady_clock::now();
        const Tally t = coxeter::dispatchDimension(p.dimension, [&](auto n) {
            return sample<decltype(n)::value>(p, scene, edges, perFacet, seed);
        });
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("%s: %zu facets, %zu points, %zu beyond the joint limits, %zu collision-free (%.2f s)\n",
                    scene.name.c_str(), t.facets, t.points, t.outside, t.free, seconds);
        for (const Eigen::VectorXd &q : t.examples)
        {
            std::printf("  free:");
            for (Eigen::Index d = 0; d < q.size(); ++d)
                std::printf(" %.9g", q(d));
            std::printf("\n");
        }
        if (quick)
            return t.free > 0 && t.facets > 0 ? 0 : 1;  // the saved proof's corner facets are free
        return t.free == 0 ? 0 : 1;
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "surface_sample: %s\n", e.what());
        return 2;
    }
}
