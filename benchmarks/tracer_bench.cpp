// Manifold tracing throughput: GUDHI's Manifold_tracing against ours (1 thread, all threads, and
// on the GPU when there is one) on identical inputs (GUDHI's own matrix and offset injected),
// side by side in one run.
//   tracer_bench            the full table (minutes: GUDHI is slow)
//   tracer_bench --quick    tiny cases, seconds (ctest smoke run)
//   tracer_bench --six      the N = 6 rows only; --big two larger N = 6 surfaces with GUDHI
//   tracer_bench MODE --only FUNCTION   the rows of one function (sphere, rbf200, rbf2000) only,
//                           so that a slow row can have a device call of its own
// Prints a Markdown table: edges, edges/s per tracer, and the speed-ups over GUDHI. The GPU
// columns: the whole trace (wall clock, the result on the host) and its kernels alone (CUDA
// events), each the median of 3 runs after a warm-up; every tracer's edge set must equal GUDHI's
// (or, without GUDHI, the CPU's), else the row says so and the program fails.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench_main.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/cuda/tracer.h"
#include "tracing_test_support.h"

using namespace tracing_test;

namespace
{
    struct Case
    {
        const char *function;  // "sphere", "rbf200" or "rbf2000"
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
        const int centres = std::strcmp(c.function, "rbf2000") == 0 ? 2000 : 200;
        const manifold::SphereFunction sphereFunction(Eigen::VectorXd::Constant(N, 0.05), 1.0);
        const manifold::RbfFunction rbfFunction = lumpyRbf(N, centres, 100 + N);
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
        std::vector<double> one, all, gpuWall, gpuKernels;
        tracing::TracedManifold traced, onDevice;
        std::unique_ptr<cuda::DeviceTracer> gpu;
        if (cuda::available())
            gpu = sphere ? std::make_unique<cuda::DeviceTracer>(sphereFunction.view())
                         : std::make_unique<cuda::DeviceTracer>(rbfFunction.view());
        for (int r = 0; r < repeats + 1; ++r)  // the first run warms caches and the allocator
        {
            tracing::TracingOptions single;
            single.threads = 1;
            const double t1 = seconds([&] { traced = tracing::traceManifold(f, ours, seeds, bounds, single); });
            const double ta = seconds([&] { traced = tracing::traceManifold(f, ours, seeds, bounds); });
            const double tg = gpu ? seconds([&] { onDevice = gpu->trace(ours, seeds, bounds); }) : 0.0;
            if (r > 0)
            {
                one.push_back(t1);
                all.push_back(ta);
                gpuWall.push_back(tg);
                gpuKernels.push_back(gpu ? gpu->lastKernelMilliseconds() / 1000.0 : 0.0);
            }
        }
        const double edges = static_cast<double>(traced.edges.size());
        const bool cpuSame = !c.withGudhi || traced.edges == gudhiKeys;
        const bool gpuSame = !gpu || (onDevice.edges == traced.edges && onDevice.points == traced.points);
        const bool same = cpuSame && gpuSame;
        auto rate = [&](double secondsTaken) { return edges / secondsTaken; };
        std::string gudhiCell = "-", gpuCells = "- | -", speedups = "- | - | -";
        char buffer[256];
        if (c.withGudhi)
        {
            std::snprintf(buffer, sizeof buffer, "%.0f", gudhiEdges / gudhiSeconds);
            gudhiCell = buffer;
        }
        if (gpu)
        {
            std::snprintf(buffer, sizeof buffer, "%.0f | %.0f", rate(median(gpuWall)), rate(median(gpuKernels)));
            gpuCells = buffer;
        }
        if (c.withGudhi)
        {
            const std::string gpuSpeedup =
                gpu ? (std::snprintf(buffer, sizeof buffer, "%.0fx", gudhiSeconds / median(gpuWall)), std::string(buffer))
                    : std::string("-");
            std::snprintf(buffer, sizeof buffer, "%.1fx | %.1fx | %s", gudhiSeconds / median(one),
                          gudhiSeconds / median(all), gpuSpeedup.c_str());
            speedups = buffer;
        }
        std::printf("| %s | %d | %.3g | %zu | %s | %.0f | %.0f | %s | %s |%s%s\n", c.function, N, c.lambda,
                    traced.edges.size(), gudhiCell.c_str(), rate(median(one)), rate(median(all)), gpuCells.c_str(),
                    speedups.c_str(), cpuSame ? "" : " EDGE SETS DIFFER", gpuSame ? "" : " GPU DIFFERS");
        std::fflush(stdout);
        return same;
    }
}  // namespace

static int run(const std::vector<std::string> &args);

int main(int argc, char **argv)
{
    return bench_main::reportingErrors("tracer_bench", argc, argv, run);
}

static int run(const std::vector<std::string> &args)
{
    const char *usage = "tracer_bench [--quick | --big | --six] [--only sphere|rbf200|rbf2000]";
    std::string mode, onlyFunction;
    for (std::size_t a = 0; a < args.size(); ++a)
        if ((args[a] == "--quick" || args[a] == "--big" || args[a] == "--six") && mode.empty())
            mode = args[a];
        else if (args[a] == "--only" && a + 1 < args.size() && onlyFunction.empty())
            onlyFunction = args[++a];
        else
            bench_main::unknownArgument(args[a], usage);
    const bool quick = mode == "--quick";
    const bool big = mode == "--big";
    const std::vector<Case> full = {
        {"sphere", 3, 0.03, true},  {"sphere", 4, 0.1, true},   {"sphere", 5, 0.3, true},   {"sphere", 6, 0.4, true},
        {"sphere", 7, 0.6, true},   {"rbf200", 3, 0.05, true},  {"rbf200", 4, 0.2, true},   {"rbf200", 5, 0.4, true},
        {"rbf200", 6, 0.65, true},  {"rbf200", 7, 0.9, true},   {"rbf2000", 3, 0.05, true}, {"rbf2000", 4, 0.2, true},
        {"rbf2000", 5, 0.4, true},  {"rbf2000", 6, 0.65, true}, {"rbf2000", 7, 0.9, true},  {"sphere", 6, 0.2, false},
        {"rbf200", 6, 0.35, false}, {"rbf2000", 6, 0.35, false},
    };
    // --big: larger N = 6 surfaces with GUDHI too (a minute each), where the GPU's fixed costs
    // per level no longer dominate; the planner's traces are larger still (1-3 million edges).
    const std::vector<Case> large = {{"sphere", 6, 0.25, true}, {"rbf200", 6, 0.45, true}};
    // --six: the N = 6 rows alone (the CUDA issue's target is at N = 6), GUDHI on the small ones.
    const bool six = mode == "--six";
    const std::vector<Case> sixes = {{"sphere", 6, 0.4, true},    {"rbf200", 6, 0.65, true}, {"rbf2000", 6, 0.65, true},
                                     {"sphere", 6, 0.2, false},   {"rbf200", 6, 0.35, false},
                                     {"rbf2000", 6, 0.35, false}};
    const std::vector<Case> small = {{"sphere", 3, 0.2, true}, {"rbf200", 4, 0.45, true}, {"sphere", 6, 0.9, true}};
    std::printf("tracer_bench: %u hardware threads, GPU: %s; edges/s, GUDHI single-threaded; speed-up = GUDHI "
                "time / ours\n\n",
                std::thread::hardware_concurrency(),
                cuda::available() ? cuda::queryDevices().devices.front().name.c_str() : "none");
    std::printf("| function | N | lambda | edges | GUDHI | ours, 1 thread | ours, all threads | GPU | GPU kernels | "
                "speed-up 1 thread | speed-up all | speed-up GPU |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    const char *only = onlyFunction.empty() ? nullptr : onlyFunction.c_str();
    bool ok = true, any = false;
    for (const Case &c : quick ? small : big ? large : six ? sixes : full)
    {
        if (only != nullptr && std::strcmp(c.function, only) != 0)
            continue;
        any = true;
        ok = coxeter::dispatchDimension(c.n, [&](auto n) { return runCase<decltype(n)::value>(c, quick ? 1 : 3); }) &&
             ok;
    }
    if (!any)
    {
        std::fprintf(stderr, "tracer_bench: no row has the function '%s' (sphere, rbf200 or rbf2000)\n", only);
        return 2;
    }
    return ok ? 0 : 1;
}
