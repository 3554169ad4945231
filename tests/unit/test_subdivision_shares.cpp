// The split of batch triangulation's fine stage over several workers (the multi-GPU backend's
// host side): cut into shares and joined again, a call gives what one worker gives, whatever
// the number of shares; a worker's error reaches the caller after every share has ended.
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <catch2/catch_test_macros.hpp>

#include "ompl_infeas/cuda/device_list.h"
#include "ompl_infeas/tracing/subdivision_shares.h"

using namespace ompl_infeas;

namespace
{
    constexpr int kN = 3;

    // A worker whose answer depends on each simplex alone, as a subdivider's does: 0-3
    // crossings per simplex (from its base), with keys, points, flags and verdicts of its own.
    void fakeSubdivide(const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                       tracing::FineCrossingBatch &out)
    {
        out = tracing::FineCrossingBatch{};
        for (std::size_t s = 0; s < count; ++s)
        {
            const std::int32_t *b = bases + s * kN;
            const int crossings = (b[0] * 7 + b[1] * 3 + b[2] + orders[s * kN]) % 4;
            for (int c = 0; c < crossings; ++c)
            {
                coxeter::EdgeKey key{};
                key.hi = static_cast<std::uint64_t>(b[0]) << 32 | static_cast<std::uint32_t>(b[1]);
                key.lo = static_cast<std::uint64_t>(b[2]) << 8 | static_cast<std::uint64_t>(c);
                out.keys.push_back(key);
                for (int i = 0; i < kN; ++i)
                    out.points.push_back(b[i] + 0.25 * c + 0.01 * i);
                out.flags.push_back(static_cast<std::uint8_t>((b[0] + c) % 4));
                out.collides.push_back(static_cast<std::uint8_t>((b[1] + c) % 2));
            }
            out.evaluations += 10;
        }
    }

    // The closure test's stand-in: one simplex per edge whose high word is even.
    void fakeUncovered(const coxeter::EdgeKey *edges, std::size_t count, const std::int32_t *, const std::uint8_t *,
                       std::size_t processedCount, std::vector<std::int32_t> &bases, std::vector<std::uint8_t> &orders)
    {
        bases.clear();
        orders.clear();
        for (std::size_t e = 0; e < count; ++e)
            if (edges[e].hi % 2 == 0)
                for (int i = 0; i < kN; ++i)
                {
                    bases.push_back(static_cast<std::int32_t>(edges[e].hi + i + processedCount));
                    orders.push_back(static_cast<std::uint8_t>(i));
                }
    }

    tracing::SubdivisionShare fakeShare()
    {
        return {fakeSubdivide, fakeUncovered};
    }

    void randomSimplices(std::size_t count, std::vector<std::int32_t> &bases, std::vector<std::uint8_t> &orders)
    {
        bases.resize(count * kN);
        orders.resize(count * kN);
        for (std::size_t i = 0; i < count * kN; ++i)
        {
            bases[i] = static_cast<std::int32_t>((i * 2654435761u) % 97) - 40;
            orders[i] = static_cast<std::uint8_t>(i % kN);
        }
    }
}  // namespace

TEST_CASE("shares cut a batch into contiguous runs that differ by one at most", "[shares]")
{
    for (const std::size_t count : {0u, 1u, 5u, 4096u, 4099u})
        for (const std::size_t shares : {1u, 2u, 3u, 8u})
        {
            CHECK(tracing::shareBegin(count, shares, 0) == 0);
            CHECK(tracing::shareBegin(count, shares, shares) == count);
            for (std::size_t i = 0; i < shares; ++i)
            {
                const std::size_t length = tracing::shareBegin(count, shares, i + 1) - tracing::shareBegin(count, shares, i);
                CHECK(length * shares + shares > count);  // length >= floor(count / shares)
                CHECK(length * shares <= count + shares);  // length <= ceil(count / shares)
            }
        }
}

TEST_CASE("a batch split over shares gives one worker's crossings in one worker's order", "[shares]")
{
    for (const std::size_t count : {0u, 1u, 2u, 3u, 17u, 4096u})
    {
        std::vector<std::int32_t> bases;
        std::vector<std::uint8_t> orders;
        randomSimplices(count, bases, orders);
        tracing::FineCrossingBatch one;
        fakeSubdivide(bases.data(), orders.data(), count, one);
        for (const std::size_t n : {1u, 2u, 3u, 8u})
        {
            tracing::SubdivisionShares shares(std::vector<tracing::SubdivisionShare>(n, fakeShare()), kN);
            tracing::FineCrossingBatch joined;
            joined.keys.resize(5);  // what was there before is replaced
            shares.subdivide(bases.data(), orders.data(), count, joined);
            INFO(count << " simplices over " << n << " shares");
            CHECK(joined.keys == one.keys);
            CHECK(joined.points == one.points);
            CHECK(joined.flags == one.flags);
            CHECK(joined.collides == one.collides);
            CHECK(joined.evaluations == one.evaluations);

            std::vector<std::int32_t> expectBases, gotBases{1, 2};
            std::vector<std::uint8_t> expectOrders, gotOrders{3};
            fakeUncovered(one.keys.data(), one.keys.size(), nullptr, nullptr, 4, expectBases, expectOrders);
            shares.uncovered(one.keys.data(), one.keys.size(), nullptr, nullptr, 4, gotBases, gotOrders);
            CHECK(gotBases == expectBases);
            CHECK(gotOrders == expectOrders);
        }
    }
}

TEST_CASE("verdicts come back only when every share with crossings checked them", "[shares]")
{
    std::vector<std::int32_t> bases;
    std::vector<std::uint8_t> orders;
    randomSimplices(64, bases, orders);
    auto unchecked = fakeShare();
    unchecked.subdivide = [](const std::int32_t *b, const std::uint8_t *o, std::size_t count,
                             tracing::FineCrossingBatch &out) {
        fakeSubdivide(b, o, count, out);
        out.collides.clear();
    };
    tracing::SubdivisionShares shares({fakeShare(), unchecked}, kN);
    tracing::FineCrossingBatch joined;
    shares.subdivide(bases.data(), orders.data(), 64, joined);
    tracing::FineCrossingBatch one;
    fakeSubdivide(bases.data(), orders.data(), 64, one);
    CHECK(joined.keys == one.keys);
    CHECK(joined.collides.empty());
}

TEST_CASE("a share's error reaches the caller once every share has ended", "[shares]")
{
    std::vector<std::int32_t> bases;
    std::vector<std::uint8_t> orders;
    randomSimplices(90, bases, orders);
    std::atomic<int> finished{0};
    auto slow = fakeShare();
    slow.subdivide = [&finished](const std::int32_t *b, const std::uint8_t *o, std::size_t count,
                                 tracing::FineCrossingBatch &out) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        fakeSubdivide(b, o, count, out);
        ++finished;
    };
    auto failing = fakeShare();
    failing.subdivide = [](const std::int32_t *, const std::uint8_t *, std::size_t, tracing::FineCrossingBatch &) {
        throw std::runtime_error("share 1 failed");
    };
    auto failingLater = failing;
    failingLater.subdivide = [](const std::int32_t *, const std::uint8_t *, std::size_t, tracing::FineCrossingBatch &) {
        throw std::logic_error("share 2 failed");
    };
    tracing::SubdivisionShares shares({slow, failing, failingLater}, kN);
    tracing::FineCrossingBatch joined;
    // The lowest failing share's error, after the slow share 0 has finished.
    CHECK_THROWS_AS(shares.subdivide(bases.data(), orders.data(), 90, joined), std::runtime_error);
    CHECK(finished == 1);
}

TEST_CASE("shares refuse an empty list, a missing function and a bad dimension", "[shares]")
{
    CHECK_THROWS_AS(tracing::SubdivisionShares({}, kN), std::invalid_argument);
    auto half = fakeShare();
    half.uncovered = nullptr;
    CHECK_THROWS_AS(tracing::SubdivisionShares({fakeShare(), half}, kN), std::invalid_argument);
    CHECK_THROWS_AS(tracing::SubdivisionShares({fakeShare()}, 0), std::invalid_argument);
}

TEST_CASE("the devices parameter reads 'all' and lists of indices, and names what it refuses", "[shares]")
{
    CHECK(cuda::parseDeviceList("all").all);
    const cuda::DeviceList list = cuda::parseDeviceList(" 0, 1,0 ");
    CHECK_FALSE(list.all);
    CHECK(list.indices == std::vector<int>{0, 1, 0});
    CHECK(cuda::deviceListName(list) == "0,1,0");
    CHECK(cuda::deviceListName(cuda::parseDeviceList("all")) == "all");
    CHECK(cuda::resolveDeviceList(cuda::parseDeviceList("all"), 3) == std::vector<int>{0, 1, 2});
    CHECK(cuda::resolveDeviceList(list, 2) == std::vector<int>{0, 1, 0});
    for (const char *bad : {"", "0,", ",1", "0,,1", "-1", "gpu0", "1.5", "99999", "ALL"})
    {
        INFO("'" << bad << "'");
        CHECK_THROWS_AS(cuda::parseDeviceList(bad), std::invalid_argument);
    }
    try
    {
        (void)cuda::resolveDeviceList(list, 1);
        FAIL("device 1 of 1 accepted");
    }
    catch (const std::invalid_argument &e)
    {
        CHECK(std::string(e.what()).find("device 1 does not exist (1 usable)") != std::string::npos);
    }
    CHECK_THROWS_AS(cuda::resolveDeviceList(cuda::parseDeviceList("all"), 0), std::invalid_argument);
}
