// Batch triangulation on the CPU (all threads) and on the GPU (the coarse trace by
// cuda::DeviceTracer, the fine stage and the closure test by cuda::DeviceSubdivider), side by
// side in one run on the same planner-shaped surfaces; the two edge sets and point sets are
// compared and must be equal. Each --devices LIST (the planner's devices parameter, such as
// "0,1" or "0,0") adds a run with the fine stage spread over those devices' shares
// (planner/device_subdivision.h), timed in the same run, beside the one-device run.
//   subdivide_bench [--quick] [--devices LIST]...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench_timing.h"
#include "ompl_infeas/cuda/device_list.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/cuda/subdivider.h"
#include "ompl_infeas/cuda/subdivision_geometry.h"
#include "ompl_infeas/cuda/tracer.h"
#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/planner/device_subdivision.h"
#include "ompl_infeas/tracing/batch_triangulation.h"
#include "bump_rbf.h"
#include "surface_seed.h"

using namespace ompl_infeas;


int main(int argc, char **argv)
{
    bool quick = false;
    std::vector<std::string> deviceLists;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--quick") == 0)
            quick = true;
        else if (std::strcmp(argv[i], "--devices") == 0 && i + 1 < argc)
            deviceLists.emplace_back(argv[++i]);
        else
        {
            std::fprintf(stderr, "subdivide_bench: unknown argument '%s'; usage: subdivide_bench [--quick] "
                                 "[--devices LIST]...\n", argv[i]);
            return 2;
        }
    }
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    if (!cuda::available())
    {
        std::printf("no usable CUDA device (%s): nothing to compare\n", cuda::queryDevices().whyNone.c_str());
        return 0;
    }
    const int usable = static_cast<int>(cuda::queryDevices().devices.size());
    std::vector<std::vector<int>> shareLists;
    for (const std::string &text : deviceLists)
    {
        try
        {
            shareLists.push_back(cuda::resolveDeviceList(cuda::parseDeviceList(text), usable));
        }
        catch (const std::invalid_argument &e)
        {
            std::fprintf(stderr, "subdivide_bench: %s\n", e.what());
            return 2;
        }
    }
    struct Case
    {
        int n, k;
        double lambda;
    };
    const std::vector<Case> cases = quick ? std::vector<Case>{{3, 4, 0.05}}
                                          : std::vector<Case>{{3, 4, 0.01}, {4, 4, 0.03}, {5, 4, 0.06}, {6, 3, 0.12}};
    const int supportVectors = quick ? 50 : 500, repeats = quick ? 1 : 3;
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::printf("%3s %2s %7s %10s | %12s %12s %12s | %8s %8s\n", "N", "k", "lambda", "fine edges", "CPU edges/s",
                "GPU edges/s", "GPU kernel/s", "speed-up", "equal");
    int failures = 0;
    for (const Case &c : cases)
    {
        std::mt19937 rng(17 + c.n);
        const manifold::RbfFunction f = test_support::lumpyBump(c.n, supportVectors, rng);
        const auto fine = coxeter::CoxeterTriangulation::coxeter(c.n, c.lambda, Eigen::VectorXd::Constant(c.n, 0.0031));
        const tracing::BoundsBox box{Eigen::VectorXd::Zero(c.n), Eigen::VectorXd::Ones(c.n)};
        const Eigen::MatrixXd seeds = test_support::seedAlongFirstAxis(f, c.n);
        tracing::BatchOptions cpuOptions;
        cpuOptions.k = c.k;
        cpuOptions.batchSize = 256;  // the planner's CPU batches
        cpuOptions.threads = threads;
        tracing::BatchTriangulation cpu;
        const double cpuSeconds = bench_timing::medianSeconds(
            repeats, [&] { cpu = tracing::batchTriangulate(f, fine, seeds, box, {}, cpuOptions); });

        cuda::DeviceSubdivider gpu(f.view(), cuda::subdivisionGeometry(fine, c.k, box));
        double kernelMs = 0.0;
        tracing::BatchOptions gpuOptions = cpuOptions;
        gpuOptions.batchSize = 4096;  // the planner's GPU batches
        gpuOptions.subdivideBatch = [&](const std::int32_t *b, const std::uint8_t *o, std::size_t count,
                                        tracing::FineCrossingBatch &out) {
            gpu.subdivide(b, o, count, out);
            kernelMs += gpu.lastKernelMilliseconds();
        };
        gpuOptions.uncoveredBatch = [&](const coxeter::EdgeKey *edges, std::size_t count, const std::int32_t *pb,
                                        const std::uint8_t *po, std::size_t processed, std::vector<std::int32_t> &bases,
                                        std::vector<std::uint8_t> &orders) {
            gpu.uncovered(edges, count, pb, po, processed, bases, orders);
            kernelMs += gpu.lastKernelMilliseconds();
        };
        cuda::DeviceTracer tracer(f.view());
        tracing::TracingOptions onDevice;
        onDevice.traceWith = [&](const coxeter::CoxeterTriangulation &t, const Eigen::MatrixXd &from,
                                 const tracing::BoundsBox &bounds, const tracing::TracingOptions &plain) {
            tracing::TracedManifold coarse = tracer.trace(t, from, bounds, plain);
            kernelMs += tracer.lastKernelMilliseconds();
            return coarse;
        };
        tracing::BatchTriangulation traced;
        std::vector<double> kernels;
        const double gpuSeconds = bench_timing::medianSeconds(repeats, [&] {
            kernelMs = 0.0;
            traced = tracing::batchTriangulate(f, fine, seeds, box, onDevice, gpuOptions);
            kernels.push_back(kernelMs);
        });
        std::sort(kernels.begin() + 1, kernels.end());  // the first is the warm-up
        const double kernelSeconds = kernels[1 + (kernels.size() - 1) / 2] / 1000.0;
        const bool equal = traced.fine.edges == cpu.fine.edges && traced.fine.points == cpu.fine.points;
        failures += equal ? 0 : 1;
        const double edges = static_cast<double>(cpu.fine.edges.size());
        std::printf("%3d %2d %7.3f %10zu | %12.3e %12.3e %12.3e | %7.1fx %8s\n", c.n, c.k, c.lambda,
                    cpu.fine.edges.size(), edges / cpuSeconds, edges / gpuSeconds, edges / kernelSeconds,
                    cpuSeconds / gpuSeconds, equal ? "yes" : "NO");
        // The same on each device list's shares (no per-kernel time: the shares overlap).
        for (std::size_t l = 0; l < shareLists.size(); ++l)
        {
            detail::DeviceSubdivision shares(f.view(), cuda::subdivisionGeometry(fine, c.k, box), shareLists[l],
                                             std::vector<cuda::DeviceCollisionChecker *>(shareLists[l].size(), nullptr),
                                             nullptr, nullptr, 0);
            tracing::BatchOptions shareOptions = cpuOptions;
            shares.attach(shareOptions, 4096);
            tracing::BatchTriangulation split;
            const double splitSeconds = bench_timing::medianSeconds(repeats, [&] {
                split = tracing::batchTriangulate(f, fine, seeds, box, onDevice, shareOptions);
            });
            const bool same = split.fine.edges == cpu.fine.edges && split.fine.points == cpu.fine.points;
            failures += same ? 0 : 1;
            std::printf("    devices %-12s %zu shares: %12.3e GPU edges/s, %5.2fx the one-device run, equal %s\n",
                        deviceLists[l].c_str(), shareLists[l].size(), edges / splitSeconds, gpuSeconds / splitSeconds,
                        same ? "yes" : "NO");
        }
    }
    std::printf("CPU: %u threads; GPU edges/s: the whole batch triangulation with the coarse trace, the fine stage "
                "and the closure test on the device (the dedupe of fine edges and the hand-back stay on the CPU); GPU "
                "kernel/s: fine edges over those kernels' time\n",
                threads);
    return failures == 0 ? 0 : 1;
}
