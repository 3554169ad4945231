// Manifold tracing throughput: GUDHI's Manifold_tracing against ours (1 thread and all threads)
// on identical inputs (GUDHI's own matrix and offset injected), side by side in one run.
//   tracer_bench            the full table (minutes: GUDHI is slow)
//   tracer_bench --quick    tiny cases, seconds (ctest smoke run)
// Prints a Markdown table: edges, edges/s per tracer, and our speed-up over GUDHI.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "tracing_test_support.h"

using namespace tracing_test;

namespace
{
    struct Case
    {
        const char *function;
        int n;
        double lambda;
        bool withGudhi;
    };

    template <class F>
    double seconds(F &&f)
    {
        const auto start = std::chrono::steady_clock::now();
        f();
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    }

    template <int N>
    bool runCase(const Case &c, int repeats)
    {
        const bool sphere = std::strcmp(c.function, "sphere") == 0;
        const manifold::SphereFunction sphereFunction(Eigen::VectorXd::Constant(N, 0.05), 1.0);
        const manifold::RbfFunction rbfFunction = lumpyRbf(N, 200, 100 + N);
        const manifold::ImplicitFunction &f = sphere ? static_cast<const manifold::ImplicitFunction &>(sphereFunction)
                                                     : rbfFunction;
        const Eigen::MatrixXd seeds = raySeeds(f, 4, 6.0, 20 + N);
        Gudhi::coxeter_triangulation::Coxeter_triangulation<> cox(N);
        cox.change_matrix(c.lambda * cox.matrix());
        cox.change_offset(Eigen::VectorXd::Constant(N, 0.0123));
        const coxeter::CoxeterTriangulation ours(cox.matrix(), cox.offset());
        const tracing::BoundsBox bounds = box(N, 100.0);

        double gudhiSeconds = 0.0;
        std::size_t gudhiEdges = 0;
        std::vector<coxeter::EdgeKey> gudhiKeys;
        if (c.withGudhi)
            gudhiSeconds = seconds([&] {
                GudhiTrace g = gudhiTrace<N>(f, cox, seeds);
                gudhiEdges = g.edges.size();
                gudhiKeys.swap(g.edges);
            });
        std::vector<double> one, all;
        tracing::TracedManifold traced;
        for (int r = 0; r < repeats + 1; ++r)  // the first run warms caches and the allocator
        {
            tracing::TracingOptions single;
            single.threads = 1;
            const double t1 = seconds([&] { traced = tracing::traceManifold(f, ours, seeds, bounds, single); });
            const double ta = seconds([&] { traced = tracing::traceManifold(f, ours, seeds, bounds); });
            if (r > 0)
            {
                one.push_back(t1);
                all.push_back(ta);
            }
        }
        const double edges = static_cast<double>(traced.edges.size());
        const bool same = !c.withGudhi || traced.edges == gudhiKeys;
        if (c.withGudhi)
            std::printf("| %s | %d | %.3g | %zu | %.0f | %.0f | %.0f | %.1fx | %.1fx |%s\n", c.function, N, c.lambda,
                        traced.edges.size(), gudhiEdges / gudhiSeconds, edges / median(one), edges / median(all),
                        gudhiSeconds / median(one), gudhiSeconds / median(all), same ? "" : " EDGE SETS DIFFER");
        else
            std::printf("| %s | %d | %.3g | %zu | - | %.0f | %.0f | - | - |\n", c.function, N, c.lambda,
                        traced.edges.size(), edges / median(one), edges / median(all));
        std::fflush(stdout);
        return same;
    }
}  // namespace

int main(int argc, char **argv)
{
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    const std::vector<Case> full = {
        {"sphere", 3, 0.03, true}, {"sphere", 4, 0.1, true},  {"sphere", 5, 0.3, true},  {"sphere", 6, 0.4, true},
        {"rbf200", 3, 0.05, true}, {"rbf200", 4, 0.2, true},  {"rbf200", 5, 0.4, true},  {"rbf200", 6, 0.65, true},
        {"sphere", 6, 0.2, false}, {"rbf200", 6, 0.35, false},
    };
    const std::vector<Case> small = {{"sphere", 3, 0.2, true}, {"rbf200", 4, 0.45, true}, {"sphere", 6, 0.9, true}};
    std::printf("tracer_bench: %u hardware threads; edges/s, GUDHI single-threaded; speed-up = GUDHI time / ours\n\n",
                std::thread::hardware_concurrency());
    std::printf("| function | N | lambda | edges | GUDHI | ours, 1 thread | ours, all threads | speed-up 1 thread | "
                "speed-up all |\n|---|---|---|---|---|---|---|---|---|\n");
    bool ok = true;
    for (const Case &c : quick ? small : full)
        ok = coxeter::dispatchDimension(c.n, [&](auto n) { return runCase<decltype(n)::value>(c, quick ? 1 : 3); }) &&
             ok;
    return ok ? 0 : 1;
}
