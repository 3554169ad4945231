// How certification hands out its edges (proof/edge_runs.h): every edge exactly once, whatever
// the workers do; the device held by one worker at a time; its runs sized to its speed.
#include <atomic>
#include <thread>
#include <vector>

#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/proof/edge_runs.h"

using ompl_infeas::proof::detail::EdgeRuns;

TEST_CASE("runs of edges cover every edge once, however the workers take them", "[proof][runs]")
{
    for (const std::size_t edges : {std::size_t{0}, std::size_t{1}, std::size_t{997}, std::size_t{100000}})
    {
        EdgeRuns runs(edges, 4, 7, 300);
        std::vector<std::atomic<int>> taken(edges);
        std::atomic<int> deviceHolders{0}, mostHolders{0};
        auto worker = [&]() {
            std::size_t begin = 0, end = 0;
            for (;;)
            {
                const bool device = runs.takeDevice();
                if (device)
                {
                    const int now = ++deviceHolders;
                    int seen = mostHolders.load();
                    while (now > seen && !mostHolders.compare_exchange_weak(seen, now))
                        ;
                }
                const bool claimed = runs.claim(device ? runs.deviceRun() : runs.cpuRun(), begin, end);
                if (claimed)
                    for (std::size_t e = begin; e < end; ++e)
                        ++taken[e];
                if (device)
                {
                    --deviceHolders;
                    runs.releaseDevice();
                }
                if (!claimed)
                    return;
            }
        };
        std::vector<std::thread> threads;
        for (int t = 0; t < 4; ++t)
            threads.emplace_back(worker);
        for (std::thread &t : threads)
            t.join();
        for (std::size_t e = 0; e < edges; ++e)
            REQUIRE(taken[e] == 1);
        CHECK(mostHolders <= 1);
        std::size_t begin = 0, end = 0;
        CHECK_FALSE(runs.claim(1, begin, end));
    }
}

TEST_CASE("the device's run is its share of what is left at the speeds measured", "[proof][runs]")
{
    // 10,000 edges, 5 workers: one feeds the device, four walk.
    EdgeRuns runs(10000, 5, 10, 4000);
    CHECK(runs.deviceRun() == 2000);  // unmeasured: an equal share
    runs.recordCpu(100, 1.0);         // a CPU worker: 100 edges a second, four of them 400
    CHECK(runs.deviceRun() == 2000);  // the device still unmeasured
    runs.recordDevice(1200, 1.0);     // the device: 1,200 a second, 3/4 of the 1,600 together
    CHECK(runs.deviceRun() == 4000);  // 7,500, at most the device's longest
    std::size_t begin = 0, end = 0;
    REQUIRE(runs.claim(8000, begin, end));
    CHECK(runs.deviceRun() == 1500);  // 3/4 of the 2,000 left
    runs.recordDevice(0, 11.0);       // now 100 a second: 1/5 of the 500 together
    CHECK(runs.deviceRun() == 400);
    REQUIRE(runs.claim(1995, begin, end));
    CHECK(runs.deviceRun() == 10);  // never less than a CPU run
    // A device whose longest run is shorter than a CPU run gets its longest.
    EdgeRuns shortDevice(10000, 2, 64, 5);
    CHECK(shortDevice.deviceRun() == 5);
}

TEST_CASE("the device is held by one worker until it lets go", "[proof][runs]")
{
    EdgeRuns runs(10, 2, 1, 1);
    CHECK(runs.takeDevice());
    CHECK_FALSE(runs.takeDevice());
    runs.releaseDevice();
    CHECK(runs.takeDevice());
}
