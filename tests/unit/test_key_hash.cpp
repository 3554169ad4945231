#include <bitset>
#include <cstdint>
#include <unordered_set>

#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/core/key_hash.h"

using ompl_infeas::mixKey;

TEST_CASE("mixKey is the splitmix64 finaliser", "[core][hash]")
{
    // splitmix64 seeded with 0 outputs mixKey(k * golden) for k = 1, 2, ...; its published first
    // outputs pin the constants and shifts down.
    constexpr std::uint64_t golden = 0x9e3779b97f4a7c15ULL;
    CHECK(mixKey(golden) == 0xe220a8397b1dcdafULL);
    CHECK(mixKey(2 * golden) == 0x6e789e6aa1b965f4ULL);
    CHECK(mixKey(3 * golden) == 0x06c45d188009454fULL);
}

TEST_CASE("mixKey spreads neighbouring lattice keys", "[core][hash]")
{
    // Packed keys of adjacent simplices differ in low bits; their hashes must not collide and must
    // differ in about half their bits, or an open-addressing table clusters.
    std::unordered_set<std::uint64_t> seen;
    double flippedBits = 0;
    constexpr int count = 1 << 16;
    for (std::uint64_t k = 0; k < count; ++k)
    {
        seen.insert(mixKey(k));
        flippedBits += static_cast<double>(std::bitset<64>(mixKey(k) ^ mixKey(k ^ 1)).count());
    }
    CHECK(seen.size() == count);
    const double mean = flippedBits / count;
    CHECK(mean > 30.0);
    CHECK(mean < 34.0);
}
