// Evaluating the learned manifold M (an RBF sum, what batch triangulation spends its time on):
// CPU with 1 thread and with all threads, against the GPU kernel alone and with its transfers,
// side by side in one run on the same points; the GPU's values are compared bit for bit.
//   rbf_bench [--quick]
#include <string>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "bench_main.h"
#include "bench_timing.h"
#include "random_rbf.h"
#include "ompl_infeas/core/parallel_for.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/cuda/rbf_evaluator.h"
#include "ompl_infeas/manifold/implicit_function.h"

using namespace ompl_infeas;

using bench_timing::medianSeconds;

namespace
{
    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    }
}  // namespace

static int run(const std::vector<std::string> &args);

int main(int argc, char **argv)
{
    return bench_main::reportingErrors("rbf_bench", argc, argv, run);
}

static int run(const std::vector<std::string> &args)
{
    bench_main::onlyFlags(args, {"--quick"}, "rbf_bench [--quick]");
    const bool quick = !args.empty();
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // lines reach a log even if the run is cut short
    const int n = 6, supportVectors = quick ? 100 : 500, repeats = quick ? 1 : 5;
    // The CPU gets a tenth of the points (its rate does not change with the count), the GPU all
    // of them (it needs millions in flight to fill).
    const std::size_t count = quick ? 20000 : 2000000, cpuCount = count / 10;
    std::mt19937 rng(9);
    const manifold::RbfFunction f = test_support::randomRbf(rng, n, supportVectors, 0.1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> points(count * n);
    for (double &x : points)
        x = u(rng);
    std::vector<double> cpu(cpuCount), gpu(count);
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::printf("RBF M(q): %d-D, %d support vectors, %zu points (CPU: the first %zu)\n", n, supportVectors, count,
                cpuCount);
    const double one = medianSeconds(repeats, [&] { f.values(points.data(), cpuCount, cpu.data()); }) / cpuCount;
    const double all = medianSeconds(repeats, [&] {
        parallelFor(cpuCount, threads, [&](std::size_t b, std::size_t e, std::size_t) {
            f.values(points.data() + b * n, e - b, cpu.data() + b);
        });
    }) / cpuCount;
    std::printf("%-28s %12.3e evaluations/s\n", "CPU, 1 thread", 1.0 / one);
    std::printf("%-28s %12.3e evaluations/s (%.1fx 1 thread)\n", ("CPU, " + std::to_string(threads) + " threads").c_str(),
                1.0 / all, one / all);
    if (!cuda::available())
    {
        std::printf("GPU: none (%s)\n", cuda::queryDevices().whyNone.c_str());
        return 0;
    }
    cuda::DeviceRbfEvaluator device(f.view());
    std::vector<double> kernel;
    const double withTransfers = medianSeconds(repeats, [&] {
        device.values(points.data(), count, gpu.data());
        kernel.push_back(device.lastKernelMilliseconds() / 1000.0);
    });
    kernel.erase(kernel.begin());  // the warm-up's
    const double kernelSeconds = median(kernel) / count, transferSeconds = withTransfers / count;
    std::size_t mismatches = 0;
    for (std::size_t k = 0; k < cpuCount; ++k)
        mismatches += std::memcmp(&cpu[k], &gpu[k], sizeof(double)) != 0 ? 1 : 0;
    std::printf("%-28s %12.3e evaluations/s (%.1fx all CPU threads)\n", "GPU kernel", 1.0 / kernelSeconds,
                all / kernelSeconds);
    std::printf("%-28s %12.3e evaluations/s (%.1fx all CPU threads)\n", "GPU with transfers", 1.0 / transferSeconds,
                all / transferSeconds);
    std::printf("GPU values differing from the CPU's: %zu of %zu\n", mismatches, cpuCount);
    return mismatches == 0 ? 0 : 1;
}
