// The colliding manifold points the planner keeps for its next trainings: a uniform sample of
// each trace, the last few traces' worth.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/planner/collision_memory.h"

using ompl_infeas::detail::CollisionMemory;
using Policy = CollisionMemory::Policy;

namespace
{
    // Trace t's point i is {t, i}.
    void offerTrace(CollisionMemory &memory, int trace, int points)
    {
        memory.beginTrace(static_cast<std::uint64_t>(trace) + 11);
        for (int i = 0; i < points; ++i)
            memory.offer({static_cast<double>(trace), static_cast<double>(i)});
        memory.commitTrace();
    }
}  // namespace

TEST_CASE("a trace's kept collisions are spread over the whole trace, not its first points", "[planner][memory]")
{
    CollisionMemory memory(1000, 100, Policy::recent);
    offerTrace(memory, 0, 10000);
    REQUIRE(memory.kept().size() == 100);
    // Each tenth of the trace (in tracing order) has some of the sample; the first 100 points,
    // which a keep-the-first rule would keep, are at most a few of them.
    std::vector<int> perTenth(10, 0);
    int early = 0;
    for (const std::vector<double> &q : memory.kept())
    {
        ++perTenth[static_cast<std::size_t>(q[1]) / 1000];
        early += q[1] < 100.0 ? 1 : 0;
    }
    for (int count : perTenth)
        CHECK(count > 0);
    CHECK(early < 10);
    // A trace smaller than the reservoir is kept whole.
    CollisionMemory small(1000, 100, Policy::recent);
    offerTrace(small, 0, 40);
    CHECK(small.kept().size() == 40);
}

TEST_CASE("later traces replace the oldest kept collisions", "[planner][memory]")
{
    CollisionMemory memory(250, 100, Policy::recent);
    for (int trace = 0; trace < 3; ++trace)
        offerTrace(memory, trace, 500);
    REQUIRE(memory.kept().size() == 250);
    std::vector<int> perTrace(3, 0);
    for (const std::vector<double> &q : memory.kept())
        ++perTrace[static_cast<std::size_t>(q[0])];
    CHECK(perTrace[0] == 50);  // half of the first trace's sample was replaced
    CHECK(perTrace[1] == 100);
    CHECK(perTrace[2] == 100);
    // A trace begun again (the planner's retrace on the CPU after a CUDA error) drops what the
    // first attempt offered.
    memory.beginTrace(1);
    for (int i = 0; i < 50; ++i)
        memory.offer({9.0, static_cast<double>(i)});
    offerTrace(memory, 3, 10);
    for (const std::vector<double> &q : memory.kept())
        CHECK(q[0] != 9.0);
    memory.clear();
    CHECK(memory.kept().empty());
}

TEST_CASE("the first policy keeps the first points offered, up to capacity, and no later ones", "[planner][memory]")
{
    CollisionMemory memory(250, 100);
    REQUIRE(memory.policy() == Policy::first);
    offerTrace(memory, 0, 200);
    offerTrace(memory, 1, 200);
    REQUIRE(memory.kept().size() == 250);
    for (std::size_t r = 0; r < 250; ++r)
    {
        const std::vector<double> &q = memory.kept()[r];
        CHECK(q[0] == (r < 200 ? 0.0 : 1.0));
        CHECK(q[1] == static_cast<double>(r < 200 ? r : r - 200));
    }
    offerTrace(memory, 2, 10);
    CHECK(memory.kept().size() == 250);
    memory.setPolicy(Policy::recent);  // drops what was kept
    CHECK(memory.kept().empty());
}
