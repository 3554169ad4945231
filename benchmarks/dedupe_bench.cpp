// Deduplicating packed edge keys on the GPU: our open-addressing hash set (DeviceTracer's) against
// CUB's radix sort + unique, on the same keys in one run (the CUDA issue asks to measure both and
// keep the faster). The keys are what a BFS level produces: 6-D edge keys of a lattice
// neighbourhood, each repeated 1-4 times, shuffled. Both ways must find the same set.
//   dedupe_bench [--quick]
#include <string>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "bench_main.h"
#include "dedupe_compare.h"
#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/cuda/devices.h"

using namespace ompl_infeas;

namespace
{
    std::vector<coxeter::EdgeKey> levelKeys(std::size_t total, std::mt19937 &rng)
    {
        std::uniform_int_distribution<int> coordinate(-300, 300), repeats(1, 4);
        std::uniform_int_distribution<unsigned> mask(1, (1u << 6) - 2);
        std::vector<coxeter::EdgeKey> keys;
        keys.reserve(total + 4);
        while (keys.size() < total)
        {
            coxeter::Edge<6> e{};
            for (int i = 0; i < 6; ++i)
                e.base.c[i] = coordinate(rng);
            e.mask = static_cast<coxeter::PartMask>(mask(rng));
            coxeter::EdgeKey key{};
            coxeter::packEdgeKey<6>(e, key);
            for (int r = repeats(rng); r > 0; --r)
                keys.push_back(key);
        }
        keys.resize(total);
        std::shuffle(keys.begin(), keys.end(), rng);
        return keys;
    }
}  // namespace

static int run(const std::vector<std::string> &args);

int main(int argc, char **argv)
{
    return bench_main::reportingErrors("dedupe_bench", argc, argv, run);
}

static int run(const std::vector<std::string> &args)
{
    bench_main::onlyFlags(args, {"--quick"}, "dedupe_bench [--quick]");
    const bool quick = !args.empty();
    if (!cuda::available())
    {
        std::printf("no usable CUDA device (%s): nothing to compare\n", cuda::queryDevices().whyNone.c_str());
        return 0;
    }
    std::printf("dedupe_bench: %s; kernel time, median of %d after a warm-up\n\n",
                cuda::queryDevices().devices.front().name.c_str(), quick ? 1 : 5);
    std::printf("| keys | distinct | hash set ms | sort + unique ms | keys/s hash | keys/s sort | same set |\n"
                "|---|---|---|---|---|---|---|\n");
    std::mt19937 rng(42);
    bool ok = true;
    for (std::size_t total : quick ? std::vector<std::size_t>{1u << 16}
                                   : std::vector<std::size_t>{1u << 20, 1u << 22, 1u << 24})
    {
        const std::vector<coxeter::EdgeKey> keys = levelKeys(total, rng);
        const cuda::detail::DedupeTiming t = cuda::detail::compareDedupe(keys, quick ? 1 : 5);
        ok = ok && t.sameSet;
        std::printf("| %zu | %zu | %.3f | %.3f | %.3e | %.3e | %s |\n", total, t.distinctByHash, t.hashMilliseconds,
                    t.sortMilliseconds, total / (t.hashMilliseconds / 1000.0), total / (t.sortMilliseconds / 1000.0),
                    t.sameSet ? "yes" : "NO");
    }
    return ok ? 0 : 1;
}
