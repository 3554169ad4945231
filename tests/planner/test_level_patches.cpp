// Local patches of a traced level (proof/level_patches.h): where they go, how large they are,
// the proof file that carries them, and a refused proof mended by them.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <catch2/generators/catch_generators.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "ompl_infeas/planner/infeasibility_prm.h"

#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/level_patches.h"
#include "ompl_infeas/proof/level_retrace.h"
#include "ompl_infeas/proof/patch_probe.h"
#include "ompl_infeas/proof/patch_rounds.h"
#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/scene/scene_checker.h"
#include "certified_room_run.h"
#include "temporary_file.h"

using namespace ompl_infeas;

namespace
{
    const std::string kScenes = OMPL_INFEAS_SCENE_DIR;

    manifold::RbfFunction plainBowl()
    {
        Eigen::MatrixXd x(1, 2);
        x << 0.5, 0.5;
        return manifold::RbfFunction(x, Eigen::VectorXd::Constant(1, 1.0), 2.0, -0.5);
    }

    // A copy of \e file, next to it with \e suffix, with its first \e from replaced by \e to.
    std::string editedCopy(const std::string &file, const std::string &from, const std::string &to,
                           const std::string &suffix)
    {
        std::ifstream in(file, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), {});
        const std::size_t at = bytes.find(from);
        REQUIRE(at != std::string::npos);
        bytes.replace(at, from.size(), to);
        std::ofstream(file + suffix, std::ios::binary) << bytes;
        return file + suffix;
    }

    std::string header(const std::string &file)
    {
        std::ifstream in(file, std::ios::binary);
        std::string all((std::istreambuf_iterator<char>(in)), {});
        return all.substr(0, all.find("end_header"));
    }
}  // namespace

TEST_CASE("a patch changes the function at its site by step times the value there, and nowhere far", "[proof][patches]")
{
    const manifold::RbfFunction f = plainBowl();
    proof::PatchSites sites;
    sites.points = {Eigen::Vector2d(0.2, 0.5), Eigen::Vector2d(0.21, 0.5), Eigen::Vector2d(0.8, 0.5),
                    Eigen::Vector2d(0.5, 0.9)};
    sites.values = {0.01, 0.004, -0.02, 0.0};
    proof::PatchOptions options;
    options.halfWidth = 0.03;
    options.step = 1.5;
    const manifold::RbfFunction patched = proof::addPatches(f, sites, options);
    // The second site lies within the spacing of the first, deeper one; the last has no direction.
    REQUIRE(patched.patchCount() == 2);
    CHECK(patched.patchGamma() == std::log(2.0) / (0.03 * 0.03));
    // The deepest first: the one at 0.8 (|-0.02|), then the one at 0.2.
    CHECK(patched.patchCentres().row(0) == Eigen::RowVector2d(0.8, 0.5));
    const auto changeAt = [&](const Eigen::Vector2d &q) { return patched.value(q) - f.value(q); };
    CHECK(std::abs(changeAt(Eigen::Vector2d(0.8, 0.5)) - 1.5 * -0.02) < 1e-12);
    CHECK(std::abs(changeAt(Eigen::Vector2d(0.2, 0.5)) - 1.5 * 0.01) < 1e-12);
    // Half the change one half-width away; nothing to speak of ten half-widths away.
    CHECK(std::abs(changeAt(Eigen::Vector2d(0.2, 0.53)) - 0.5 * 1.5 * 0.01) < 1e-6);
    CHECK(std::abs(changeAt(Eigen::Vector2d(0.5, 0.5))) < 1e-12);
    // A second round goes after the first.
    const manifold::RbfFunction again = proof::addPatches(patched, sites, options);
    CHECK(again.patchCount() == 4);
    // No site with a direction: no patch.
    proof::PatchSites flat;
    flat.points = {Eigen::Vector2d(0.3, 0.3)};
    flat.values = {0.0};
    CHECK(proof::addPatches(f, flat, options).patchCount() == 0);
}

TEST_CASE("a Wendland patch makes the same change at its site and none at all beyond its support", "[proof][patches]")
{
    // Its width: 1/2 at the half-width in every dimension the lattice has.
    for (int n = 2; n <= 8; ++n)
    {
        const double g = proof::patchGammaFor(manifold::PatchShape::Wendland, n, 0.04);
        INFO("n = " << n);
        CHECK(std::abs(manifold::wendlandBump(g * 0.04 * 0.04, n, nullptr) - 0.5) < 1e-12);
        CHECK(manifold::wendlandBump(g * 0.2 * 0.2, n, nullptr) == 0.0);
    }
    const manifold::RbfFunction f = plainBowl();
    proof::PatchSites sites;
    sites.points = {Eigen::Vector2d(0.2, 0.5), Eigen::Vector2d(0.8, 0.5), Eigen::Vector2d(0.83, 0.52)};
    sites.values = {0.01, -0.02, -0.01};
    proof::PatchOptions options;
    options.halfWidth = 0.03;
    options.shape = manifold::PatchShape::Wendland;
    const manifold::RbfFunction patched = proof::addPatches(f, sites, options);
    REQUIRE(patched.patchCount() == 3);  // the third is 1.2 half-widths from the second: its own patch
    CHECK(patched.patchShape() == manifold::PatchShape::Wendland);
    const auto changeAt = [&](const Eigen::Vector2d &q) { return patched.value(q) - f.value(q); };
    // The bumps overlap near 0.8: their coefficients solve for every site's change at once.
    for (std::size_t s = 0; s < sites.points.size(); ++s)
        CHECK(std::abs(changeAt(sites.points[s]) - 1.5 * sites.values[s]) < 1e-12);
    CHECK(std::abs(changeAt(Eigen::Vector2d(0.2, 0.53)) - 0.5 * 1.5 * 0.01) < 1e-12);
    // Beyond the supports (radius 0.03 / t_half, under 0.12 in 2-D) the function is f's, bit for bit.
    const double radius = 1.0 / std::sqrt(patched.patchGamma());
    CHECK(radius < 0.12);
    for (const Eigen::Vector2d &far : {Eigen::Vector2d(0.2 + radius * 1.0001, 0.5), Eigen::Vector2d(0.5, 0.5),
                                       Eigen::Vector2d(0.2, 0.5 - radius * 1.0001), Eigen::Vector2d(0.5, 0.9)})
        CHECK(patched.value(far) == f.value(far));
    CHECK(changeAt(Eigen::Vector2d(0.2 + radius * 0.9, 0.5)) > 0.0);
    // A second round must keep the shape.
    options.shape = manifold::PatchShape::Gaussian;
    CHECK_THROWS_WITH(proof::addPatches(patched, sites, options), Catch::Matchers::ContainsSubstring("shape differs"));
}

namespace
{
    // A refusal with `failed` failed facets of 1,000, all examined, and one failure site that
    // gives addPatches a direction.
    proof::PatchStart refusalWith(const manifold::RbfFunction &function, std::size_t failed, double site)
    {
        proof::PatchStart start{function, {}, {}};
        start.sites.points = {Eigen::Vector2d(site, 0.5)};
        start.sites.values = {0.01};
        start.certification.facets = 1000;
        start.certification.certified = 1000 - failed;
        start.certification.freeFacets = failed;
        return start;
    }
}  // namespace

TEST_CASE("patch rounds go on from the best refusal while each leaves fewer failures, and stop otherwise",
          "[proof][patches]")
{
    proof::PatchOptions options;
    options.halfWidth = 0.03;
    const proof::PatchStart from = refusalWith(plainBowl(), 50, 0.2);
    std::vector<int> patchCounts;
    // Each round is handed the best surface so far plus one patch: the rounds' counts say so.
    const auto falling = [&](std::vector<std::size_t> failures, bool certifiedAtEnd) {
        return [&patchCounts, failures, certifiedAtEnd](const manifold::RbfFunction &patched,
                                                        int round) -> proof::PatchRoundResult {
            patchCounts.push_back(patched.patchCount());
            const auto k = static_cast<std::size_t>(round - 1);
            if (k == failures.size())
                return {certifiedAtEnd, std::nullopt};
            return {false, refusalWith(patched, failures[k], 0.2 + 0.1 * round)};
        };
    };
    SECTION("certified after two refusals that each left fewer")
    {
        CHECK(proof::runPatchRounds(from, 8, options, falling({20, 5}, true)));
        CHECK(patchCounts == std::vector<int>{1, 2, 3});
    }
    SECTION("a round that leaves no fewer is tried again from the same surface, once")
    {
        // Round 3 patches round 1's surface again (2 patches), at half the change; it leaves
        // fewer, so round 4 goes on from it.
        CHECK(proof::runPatchRounds(from, 8, options, falling({20, 20, 1}, true)));
        CHECK(patchCounts == std::vector<int>{1, 2, 2, 3});
    }
    SECTION("a halved round that leaves no fewer either ends the rounds")
    {
        CHECK_FALSE(proof::runPatchRounds(from, 8, options, falling({20, 20, 20, 1}, true)));
        CHECK(patchCounts == std::vector<int>{1, 2, 2});
    }
    SECTION("halved tries go on halving while each leaves fewer than the try before, up to three")
    {
        // Round 1 leaves 20; rounds 2-5 patch its surface at 1, 1/2, 1/4 and 1/8 of the change,
        // each closer than the last but none below 20; after the third halving the rounds end.
        const Eigen::Vector2d site(0.3, 0.5);
        std::vector<double> changes;
        const std::vector<std::size_t> failures{20, 40, 30, 25, 22, 1};
        double before = 0.0;
        CHECK_FALSE(proof::runPatchRounds(from, 8, options,
                                          [&](const manifold::RbfFunction &f, int round) -> proof::PatchRoundResult {
                                              if (round == 1)
                                                  before = f.value(site);
                                              else
                                                  changes.push_back(f.value(site) - before);
                                              return {false, refusalWith(f, failures[round - 1], 0.3)};
                                          }));
        REQUIRE(changes.size() == 4);
        for (std::size_t k = 0; k < changes.size(); ++k)
            CHECK(std::abs(changes[k] - 1.5 * 0.01 / static_cast<double>(1 << k)) < 1e-12);
        CHECK(proof::mostHalvings == 3);
    }
    SECTION("a halved try no closer than the try before ends the rounds")
    {
        CHECK_FALSE(proof::runPatchRounds(from, 8, options, falling({20, 40, 30, 30, 1}, true)));
        CHECK(patchCounts == std::vector<int>{1, 2, 2, 2});
    }
    SECTION("a halved try that beats the best goes on from it, with a full change")
    {
        // 50 -> 20; 40, then its half 30, then its quarter 10 beats 20: round 5 patches that
        // surface (3 patches), and leaves 10 again, so its half follows.
        CHECK(proof::runPatchRounds(from, 8, options, falling({20, 40, 30, 10, 10, 5}, true)));
        CHECK(patchCounts == std::vector<int>{1, 2, 2, 2, 3, 3, 4});
    }
    SECTION("a round that improves after a halved one may be halved again")
    {
        // 50 -> 20, then 20 (halved: 10), then 10 (halved: 5), then certified.
        CHECK(proof::runPatchRounds(from, 8, options, falling({20, 20, 10, 10, 5}, true)));
        CHECK(patchCounts == std::vector<int>{1, 2, 2, 3, 3, 4});
    }
    SECTION("a round that is not refused (free vertices, or stopped) ends the rounds")
    {
        CHECK_FALSE(proof::runPatchRounds(from, 8, options, falling({}, false)));
        CHECK(patchCounts == std::vector<int>{1});
    }
    SECTION("the round limit ends them")
    {
        CHECK_FALSE(proof::runPatchRounds(from, 2, options, falling({40, 30, 20}, true)));
        CHECK(patchCounts == std::vector<int>{1, 2});
    }
    SECTION("the halved round asks for half of the change at the same site")
    {
        const Eigen::Vector2d site(0.3, 0.5);  // round 1's failure, patched by rounds 2 and 3
        std::vector<manifold::RbfFunction> patched;
        const std::vector<std::size_t> failures{20, 20, 20};
        CHECK_FALSE(proof::runPatchRounds(from, 8, options,
                                          [&](const manifold::RbfFunction &f, int round) -> proof::PatchRoundResult {
                                              patched.push_back(f);
                                              return {false, refusalWith(f, failures[round - 1], 0.3)};
                                          }));
        REQUIRE(patched.size() == 3);
        const double before = patched[0].value(site);
        CHECK(std::abs(patched[1].value(site) - (before + 1.5 * 0.01)) < 1e-12);
        CHECK(std::abs(patched[2].value(site) - (before + 0.75 * 0.01)) < 1e-12);
        CHECK(proof::halvedSites(from.sites).values == std::vector<double>{0.005});
    }
    SECTION("failures that give no direction add no patch, and no round is traced")
    {
        proof::PatchStart flat = from;
        flat.sites.values = {0.0};
        CHECK_FALSE(proof::runPatchRounds(flat, 8, options, falling({}, true)));
        CHECK(patchCounts.empty());
    }
}

TEST_CASE("patches go from each refused level in turn, the fewest failures first, until one is certified",
          "[proof][patches]")
{
    proof::PatchOptions options;
    options.halfWidth = 0.03;
    struct Level
    {
        double shift;
        proof::PatchStart start;
    };
    // Listed as traced: M = 0 left 80 failures, M = -0.2 left 10, M = -0.1 left 30. Each start's
    // failure site tells the rounds traced from it apart (the patch's centre).
    std::vector<Level> levels{{0.0, refusalWith(plainBowl(), 80, 0.2)},
                              {-0.2, refusalWith(plainBowl(), 10, 0.4)},
                              {-0.1, refusalWith(plainBowl(), 30, 0.6)}};
    std::vector<double> begun;
    double current = 0.0;
    const auto begin = [&](const Level &level) {
        begun.push_back(level.shift);
        current = level.shift;
        return true;
    };
    // Rounds from the level in \p certifiedFrom are certified at once; from any other, the first
    // round meets free space (not refused), which ends the rounds from that level.
    const auto certifiedFrom = [&](double shift) {
        return [&current, shift](const manifold::RbfFunction &, int) -> proof::PatchRoundResult {
            return {current == shift, std::nullopt};
        };
    };
    SECTION("the second in order is the one certified")
    {
        const int k = proof::patchFromEach(levels, 4, options, begin, certifiedFrom(-0.1));
        CHECK(begun == std::vector<double>{-0.2, -0.1});
        REQUIRE(k == 1);
        CHECK(levels[static_cast<std::size_t>(k)].shift == -0.1);
    }
    SECTION("the last in order, after the two before it failed")
    {
        CHECK(proof::patchFromEach(levels, 4, options, begin, certifiedFrom(0.0)) == 2);
        CHECK(begun == std::vector<double>{-0.2, -0.1, 0.0});
    }
    SECTION("none certified: every level was tried")
    {
        CHECK(proof::patchFromEach(levels, 4, options, begin, certifiedFrom(1.0)) == -1);
        CHECK(begun.size() == 3);
    }
    SECTION("begin's false (time up) stops before the next level")
    {
        const auto stopAfterOne = [&](const Level &level) {
            begin(level);
            return begun.size() < 2;
        };
        CHECK(proof::patchFromEach(levels, 4, options, stopAfterOne, certifiedFrom(-0.1)) == -1);
        CHECK(begun == std::vector<double>{-0.2, -0.1});
    }
    SECTION("no rounds: no level is begun")
    {
        CHECK(proof::patchFromEach(levels, 0, options, begin, certifiedFrom(-0.2)) == -1);
        CHECK(begun.empty());
    }
}

namespace
{
    // A shifted level (shift 0.1) that met free space at `count` vertices near x = site.
    proof::Overshoot overshootWith(std::size_t count, double site)
    {
        proof::Overshoot o{plainBowl(), {}, 0.1};
        for (std::size_t k = 0; k < count; ++k)
        {
            o.sites.points.emplace_back(Eigen::Vector2d(site + 0.001 * static_cast<double>(k), 0.5));
            o.sites.values.push_back(0.0);
            o.sites.changes.push_back(-0.1);
        }
        return o;
    }

    // A traceRound that plays \p script, one outcome a round: "free N" (met free space at the N
    // vertices freeAt(N, round) gives), "refused N" (N failed facets, its failure at x =
    // refusedAt), "certified", or "other" (not refused, no free vertices kept; also past the
    // script's end). Each round is logged to \p rounds as "ROUND:PATCHES:OUTCOME" and its
    // function kept in \p traced.
    template <class FreeAt>
    auto scriptedRounds(std::vector<std::string> &rounds, std::vector<manifold::RbfFunction> &traced,
                        std::vector<std::string> script, FreeAt freeAt, double refusedAt)
    {
        return [&rounds, &traced, script = std::move(script), freeAt, refusedAt](
                   const manifold::RbfFunction &patched, int round) -> proof::PatchRoundResult {
            const std::string step = rounds.size() < script.size() ? script[rounds.size()] : "other";
            rounds.push_back(std::to_string(round) + ":" + std::to_string(patched.patchCount()) + ":" + step);
            traced.push_back(patched);
            const auto number = [&step] { return static_cast<std::size_t>(std::stoul(step.substr(step.find(' ') + 1))); };
            if (step == "certified")
                return {true, std::nullopt};
            if (step.rfind("free", 0) == 0)
                return {false, std::nullopt, freeAt(number(), round)};
            if (step.rfind("refused", 0) == 0)
                return {false, refusalWith(patched, number(), refusedAt)};
            return {};
        };
    }
}  // namespace

TEST_CASE("pull-back rounds go on while each meets fewer free vertices, and hand a refusal to patch rounds",
          "[proof][patches]")
{
    proof::PatchOptions options;
    options.halfWidth = 0.03;
    std::vector<std::string> rounds;
    std::vector<manifold::RbfFunction> traced;
    const auto scripted = [&](std::vector<std::string> script) {
        return scriptedRounds(rounds, traced, std::move(script),
                              [](std::size_t count, int) { return overshootWith(count, 0.7).sites; }, 0.3);
    };
    SECTION("fewer free vertices each round, then certified")
    {
        CHECK(proof::runPullBackRounds(overshootWith(5, 0.2), 8, options, scripted({"free 3", "free 1", "certified"})));
        CHECK(rounds == std::vector<std::string>{"1:1:free 3", "2:2:free 1", "3:3:certified"});
    }
    SECTION("as many free vertices as before ends the rounds")
    {
        CHECK_FALSE(proof::runPullBackRounds(overshootWith(2, 0.2), 8, options, scripted({"free 2", "certified"})));
        CHECK(rounds.size() == 1);
    }
    SECTION("a refusal goes on as patch rounds from its failures, which may certify it")
    {
        CHECK(proof::runPullBackRounds(overshootWith(1, 0.2), 8, options,
                                       scripted({"refused 40", "refused 10", "certified"})));
        // Patch round 1 from the refusal carries the pull-back's patch and one at its failure.
        CHECK(rounds == std::vector<std::string>{"1:1:refused 40", "1:2:refused 10", "2:3:certified"});
    }
    SECTION("free vertices with no way back (too many, or not collected) end the rounds")
    {
        CHECK_FALSE(proof::runPullBackRounds(overshootWith(1, 0.2), 8, options, scripted({"other"})));
        CHECK(rounds.size() == 1);
    }
    SECTION("each overshoot in turn, the fewest free vertices first")
    {
        std::vector<proof::Overshoot> overshoots{overshootWith(9, 0.2), overshootWith(1, 0.4), overshootWith(4, 0.6)};
        overshoots[0].shift = 0.3;
        overshoots[1].shift = 0.1;
        overshoots[2].shift = 0.2;
        std::vector<double> begun;
        const auto begin = [&](const proof::Overshoot &o) {
            begun.push_back(o.shift);
            return true;
        };
        // The first two are not certified (the script's "other"), the third is.
        const auto thirdCertified = [&](const manifold::RbfFunction &, int) -> proof::PatchRoundResult {
            return {begun.size() == 3, std::nullopt};
        };
        CHECK(proof::pullBackEach(overshoots, 4, options, begin, thirdCertified) == 2);
        CHECK(begun == std::vector<double>{0.1, 0.2, 0.3});
        CHECK(overshoots[2].sites.points.size() == 9);
    }
}

TEST_CASE("a patch round that met free space at a few vertices steps back halfway there, while each meets fewer",
          "[proof][patches]")
{
    proof::PatchOptions options;
    options.halfWidth = 0.03;
    // 50 failed facets of 1,000 at (0.2, 0.5), where round 1's patch goes.
    const proof::PatchStart from = refusalWith(plainBowl(), 50, 0.2);
    const Eigen::Vector2d site(0.2, 0.5);
    std::vector<std::string> rounds;
    std::vector<manifold::RbfFunction> traced;
    // "free N": N vertices, the first at the patch's site, or \p drift further along x each round.
    const auto scripted = [&](std::vector<std::string> script, double drift = 0.0) {
        const auto freeAt = [drift](std::size_t count, int round) {
            proof::PatchSites sites;
            for (std::size_t k = 0; k < count; ++k)
                sites.points.emplace_back(Eigen::Vector2d(0.2 + drift * (round - 1) + 0.001 * static_cast<double>(k), 0.5));
            return sites;
        };
        return scriptedRounds(rounds, traced, std::move(script), freeAt, 0.6);
    };
    SECTION("a step back, then certified: half of the round's change undone at the free vertex")
    {
        CHECK(proof::runPatchRounds(from, 8, options, scripted({"free 1", "certified"})));
        CHECK(rounds == std::vector<std::string>{"1:1:free 1", "2:2:certified"});
        // Round 1 raised the bowl by 1.5 x 0.01 at the site; the step back lowers it by half that.
        const double before = from.function.value(site);
        CHECK(std::abs(traced[0].value(site) - (before + 0.015)) < 1e-12);
        CHECK(std::abs(traced[1].value(site) - (before + 0.0075)) < 1e-12);
    }
    SECTION("step backs go on while each meets fewer free vertices, halving what is left each time")
    {
        CHECK(proof::runPatchRounds(from, 8, options, scripted({"free 3", "free 2", "free 1", "certified"})));
        REQUIRE(rounds.size() == 4);
        const double before = from.function.value(site);
        // The rounds are from the surface patched last, each asking for half of what is left.
        CHECK(std::abs(traced[2].value(site) - (before + 0.015 / 4)) < 1e-6);
        CHECK(std::abs(traced[3].value(site) - (before + 0.015 / 8)) < 1e-6);
    }
    SECTION("a step back that meets as many free vertices is followed by one that undoes all of the change")
    {
        CHECK(proof::runPatchRounds(from, 8, options, scripted({"free 2", "free 2", "certified"})));
        REQUIRE(rounds.size() == 3);
        // Round 2 took the site halfway back; round 3 all the way, to the surface patched.
        const double before = from.function.value(site);
        CHECK(std::abs(traced[1].value(site) - (before + 0.0075)) < 1e-12);
        CHECK(std::abs(traced[2].value(site) - before) < 1e-12);
    }
    SECTION("after a whole step back, the step backs go on while each meets fewer, whole")
    {
        // Each round's free vertices a little further along, where the change is not yet undone.
        CHECK(proof::runPatchRounds(from, 8, options,
                                    scripted({"free 3", "free 3", "free 2", "free 1", "certified"}, 0.004)));
        CHECK(rounds.size() == 5);
    }
    SECTION("a whole step back that meets no fewer ends the rounds")
    {
        CHECK_FALSE(proof::runPatchRounds(from, 8, options, scripted({"free 2", "free 2", "free 2", "certified"})));
        CHECK(rounds.size() == 3);
        rounds.clear();
        CHECK_FALSE(proof::runPatchRounds(from, 8, options, scripted({"free 2", "free 3", "free 3", "certified"})));
        CHECK(rounds.size() == 3);
    }
    SECTION("a step back refused with fewer failures goes on as patch rounds from its failures")
    {
        CHECK(proof::runPatchRounds(from, 8, options, scripted({"free 2", "refused 10", "certified"})));
        // Round 3 patches the stepped-back surface (2 patches) at its failure.
        CHECK(rounds == std::vector<std::string>{"1:1:free 2", "2:2:refused 10", "3:3:certified"});
    }
    SECTION("a step back refused with no fewer failures than the surface patched is followed by the round halved")
    {
        CHECK(proof::runPatchRounds(from, 8, options, scripted({"free 2", "refused 50", "certified"})));
        // Round 3 patches the surface that round 1 patched (no patches) at half of round 1's change.
        CHECK(rounds == std::vector<std::string>{"1:1:free 2", "2:2:refused 50", "3:1:certified"});
        const double before = from.function.value(site);
        CHECK(std::abs(traced[2].value(site) - (before + 0.0075)) < 1e-12);
    }
    SECTION("a halved round after a step back that leaves no fewer than the step back ends them")
    {
        CHECK_FALSE(proof::runPatchRounds(from, 8, options, scripted({"free 2", "refused 50", "refused 60", "certified"})));
        CHECK(rounds.size() == 3);
    }
    SECTION("each step back is a round: the round limit ends them")
    {
        CHECK_FALSE(proof::runPatchRounds(from, 2, options, scripted({"free 3", "free 2", "certified"})));
        CHECK(rounds.size() == 2);
        rounds.clear();
        CHECK_FALSE(proof::runPatchRounds(from, 1, options, scripted({"free 1", "certified"})));
        CHECK(rounds.size() == 1);
    }
    SECTION("a round not refused with no free vertices kept ends them")
    {
        CHECK_FALSE(proof::runPatchRounds(from, 8, options, scripted({"other", "certified"})));
        CHECK(rounds.size() == 1);
    }
}

TEST_CASE("a step back asks each free vertex for a share of the change from the surface before to the one patched",
          "[proof][patches]")
{
    const manifold::RbfFunction before = plainBowl();
    proof::PatchSites round;
    round.points = {Eigen::Vector2d(0.2, 0.5)};
    round.values = {0.01};
    proof::PatchOptions options;
    options.halfWidth = 0.03;
    const manifold::RbfFunction patched = proof::addPatches(before, round, options);
    proof::PatchSites free;
    free.points = {Eigen::Vector2d(0.2, 0.5), Eigen::Vector2d(0.23, 0.5), Eigen::Vector2d(0.9, 0.5)};
    free.changes = {7.0, 7.0, 7.0};  // replaced
    const proof::PatchSites back = proof::stepBackSites(free, before, patched, 0.5);
    REQUIRE(back.points == free.points);
    REQUIRE(back.values.size() == 3);
    REQUIRE(back.changes.size() == 3);
    for (std::size_t k = 0; k < 3; ++k)
    {
        CHECK(back.values[k] == patched.value(free.points[k]));
        CHECK(back.changes[k] == 0.5 * (before.value(free.points[k]) - patched.value(free.points[k])));
    }
    // At the patch's centre the round changed M by 1.5 x 0.01, a half-width away by half that,
    // and far away by nothing: so the step back asks for -0.0075, about -0.00375 and 0.
    CHECK(std::abs(back.changes[0] + 0.0075) < 1e-12);
    CHECK(std::abs(back.changes[1] + 0.00375) < 1e-6);
    CHECK(std::abs(back.changes[2]) < 1e-12);
}

TEST_CASE("a probed patch moves the surface toward the band of collision along the gradient, not by the value",
          "[proof][patches]")
{
    // A circle of radius r about (0.5, 0.5): M = exp(-20 |q - c|^2) - 0.5, inner (M > 0) inside.
    Eigen::MatrixXd x(1, 2);
    x << 0.5, 0.5;
    const manifold::RbfFunction f(x, Eigen::VectorXd::Constant(1, 1.0), 20.0, -0.5);
    const double r = std::sqrt(std::log(2.0) / 20.0);
    // Collision: the strip 0.72 <= q0 <= 0.76, outside the circle on its right; free elsewhere.
    const double bandLow = 0.72, bandHigh = 0.76;
    const proof::UnitCollision collides = [&](const Eigen::VectorXd &q) { return q(0) >= bandLow && q(0) <= bandHigh; };
    proof::PatchSites sites;
    // On the surface: the right-hand point, 0.034 short of the band, whose value (about 0) says
    // nothing; and the top one, whose line (vertical) meets no collision.
    sites.points = {Eigen::Vector2d(0.5 + r, 0.5), Eigen::Vector2d(0.5, 0.5 + r)};
    sites.values = {f.value(sites.points[0]), f.value(sites.points[1])};
    REQUIRE(std::abs(sites.values[0]) < 1e-12);
    proof::ProbeOptions probing;
    probing.reach = 0.1;
    probing.spacing = 0.0025;
    probing.maxMove = 0.1;
    proof::probePatchTargets(sites, f, collides, probing);
    REQUIRE(sites.changes.size() == 2);
    // The band's middle is 0.054 outward: to first order the value there must rise by the
    // slope (2 gamma r exp(-gamma r^2) = 20 r) times that, within half a probe step.
    const double slope = 20.0 * r;
    const double middle = 0.5 * (bandLow + bandHigh) - (0.5 + r);
    CHECK(std::abs(sites.changes[0] - slope * middle) <= slope * probing.spacing);
    CHECK(sites.changes[1] == 0.0);
    // A patch as wide as the move puts the new zero on the line inside the band.
    proof::PatchOptions options;
    options.halfWidth = 0.06;
    const manifold::RbfFunction patched = proof::addPatches(f, sites, options);
    REQUIRE(patched.patchCount() == 1);
    CHECK(patched.value(Eigen::Vector2d(bandLow, 0.5)) > 0.0);
    CHECK(patched.value(Eigen::Vector2d(bandHigh, 0.5)) < 0.0);
    // The value-sized patch (step times about 0) leaves the surface where it was.
    proof::PatchSites byValue = sites;
    byValue.changes.clear();
    CHECK(proof::addPatches(f, byValue, options).value(Eigen::Vector2d(bandLow, 0.5)) < 0.0);
    // A site inside the band probes its own run: its middle is 0.74 - 0.73 = 0.01 outward.
    proof::PatchSites inside;
    inside.points = {Eigen::Vector2d(0.73, 0.5)};
    inside.values = {f.value(inside.points[0])};
    proof::probePatchTargets(inside, f, collides, probing);
    const double slopeThere = 40.0 * 0.23 * std::exp(-20.0 * 0.23 * 0.23);
    CHECK(std::abs(inside.changes[0] - (-inside.values[0] + slopeThere * 0.01)) <= slopeThere * probing.spacing);
    // A move beyond maxMove is cut to it.
    proof::PatchSites capped = sites;
    probing.maxMove = 0.02;
    proof::probePatchTargets(capped, f, collides, probing);
    CHECK(std::abs(capped.changes[0] - slope * 0.02) < 1e-9);
    // A mismatched changes vector is refused.
    proof::PatchSites bad = sites;
    bad.changes.pop_back();
    CHECK_THROWS_AS(proof::addPatches(f, bad, options), std::invalid_argument);
    proof::PatchSites fewerValues = byValue;
    fewerValues.values.pop_back();
    CHECK_THROWS_AS(proof::addPatches(f, fewerValues, options), std::invalid_argument);
}

TEST_CASE("a level's free vertices become sites that ask for one change each, up to a cap", "[proof][patches]")
{
    const proof::InfeasibilityProof p = proof::loadProof(OMPL_INFEAS_CHORD_PROOF);
    const auto n = static_cast<std::size_t>(p.dimension);
    // Call the points right of the room's centre (their median x) free: which they are is known
    // from the file.
    std::vector<double> xs;
    for (std::size_t k = 0; k < p.edges.size(); ++k)
        xs.push_back(p.toConfiguration(p.points.data() + k * n)(0));
    std::nth_element(xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(xs.size() / 2), xs.end());
    const double middle = xs[xs.size() / 2];
    const auto freeRight = [middle](const double *q) { return q[0] > middle; };
    std::vector<Eigen::VectorXd> right;
    for (std::size_t k = 0; k < p.edges.size(); ++k)
        if (p.toConfiguration(p.points.data() + k * n)(0) > middle)
            right.emplace_back(Eigen::Map<const Eigen::VectorXd>(p.points.data() + k * n, p.dimension));
    REQUIRE(right.size() > 3);
    REQUIRE(right.size() < p.edges.size());
    const proof::PatchSites all = proof::freeVertexSites(p, freeRight, -0.25, p.edges.size());
    REQUIRE(all.points.size() == right.size());
    CHECK(all.points == right);
    CHECK(all.changes == std::vector<double>(right.size(), -0.25));
    REQUIRE(all.values.size() == right.size());
    CHECK(all.values[0] == p.function().value(right[0]));
    // The cap keeps the first ones in the proof's order.
    const proof::PatchSites three = proof::freeVertexSites(p, freeRight, -0.25, 3);
    CHECK(three.points == std::vector<Eigen::VectorXd>(right.begin(), right.begin() + 3));
    // Nothing free: no site.
    CHECK(proof::freeVertexSites(p, [](const double *) { return false; }, -0.25, 10).points.empty());
    // The planner's pull-back sites are made from its trace's free points by the same rule: the
    // same points give the same sites, whichever function they ask of.
    const proof::PatchSites same = proof::sitesAsking(right, p.function(), -0.25);
    CHECK(same.points == all.points);
    CHECK(same.values == all.values);
    CHECK(same.changes == all.changes);
    const manifold::RbfFunction shifted = p.function().withBias(p.function().bias() + 0.5);
    const proof::PatchSites other = proof::sitesAsking(right, shifted, 0.125);
    REQUIRE(other.values.size() == right.size());
    CHECK(other.values[0] == shifted.value(right[0]));
    CHECK(other.values[0] != all.values[0]);
    CHECK(other.changes == std::vector<double>(right.size(), 0.125));
    CHECK(proof::sitesAsking({}, shifted, 0.125).points.empty());
}

TEST_CASE("a proof with patches is written as version 3 (4 with Wendland patches) and read back whole; one without stays version 2",
          "[proof][patches]")
{
    const proof::InfeasibilityProof saved = proof::loadProof(OMPL_INFEAS_CHORD_PROOF);
    const std::string plainFile = test_support::temporaryFile("patches_plain.proof");
    proof::saveProof(saved, plainFile);
    CHECK_THAT(header(plainFile), Catch::Matchers::ContainsSubstring("version 2\n"));
    CHECK_THAT(header(plainFile), !Catch::Matchers::ContainsSubstring("patches"));

    proof::InfeasibilityProof p = saved;
    p.patchCentres = Eigen::MatrixXd(2, 2);
    p.patchCentres << 0.4, 0.5, 0.6, 0.7;
    p.patchCoefficients = Eigen::Vector2d(0.25, -0.125);
    p.patchGamma = 500.0;
    const std::string file = test_support::temporaryFile("patches.proof");
    proof::saveProof(p, file);
    CHECK_THAT(header(file), Catch::Matchers::ContainsSubstring("version 3\n"));
    CHECK_THAT(header(file), Catch::Matchers::ContainsSubstring("patches 2\npatch_gamma 500\n"));
    const proof::InfeasibilityProof loaded = proof::loadProof(file);
    CHECK(loaded.patchCentres == p.patchCentres);
    CHECK(loaded.patchCoefficients == p.patchCoefficients);
    CHECK(loaded.patchGamma == 500.0);
    CHECK(loaded.edges == p.edges);
    CHECK(loaded.points == p.points);
    const Eigen::Vector2d q(0.45, 0.55);
    CHECK(loaded.function().value(q) == p.function().value(q));
    CHECK(p.function().value(q) != saved.function().value(q));

    // A version 3 file must say how many patches it has; a version 2 file has none.
    CHECK_THROWS_WITH(proof::loadProof(editedCopy(file, "patches 2\n", "", ".nocount")),
                      Catch::Matchers::ContainsSubstring("'patches' is missing"));

    // Wendland patches: version 4, with the shape, read back whole; Gaussian ones stay version 3.
    CHECK_THAT(header(file), !Catch::Matchers::ContainsSubstring("patch_shape"));
    CHECK(loaded.patchShape == manifold::PatchShape::Gaussian);
    proof::InfeasibilityProof w = p;
    w.patchShape = manifold::PatchShape::Wendland;
    w.patchGamma = 40.0;
    const std::string wendlandFile = test_support::temporaryFile("patches_wendland.proof");
    proof::saveProof(w, wendlandFile);
    CHECK_THAT(header(wendlandFile), Catch::Matchers::ContainsSubstring("version 4\n"));
    CHECK_THAT(header(wendlandFile), Catch::Matchers::ContainsSubstring("patch_gamma 40\npatch_shape wendland\n"));
    const proof::InfeasibilityProof wLoaded = proof::loadProof(wendlandFile);
    CHECK(wLoaded.patchShape == manifold::PatchShape::Wendland);
    CHECK(wLoaded.function().patchShape() == manifold::PatchShape::Wendland);
    CHECK(wLoaded.function().value(q) == w.function().value(q));
    CHECK(w.function().value(q) != p.function().value(q));
    CHECK_THROWS_WITH(
        proof::loadProof(editedCopy(wendlandFile, "patch_shape wendland", "patch_shape triangle", ".badshape")),
        Catch::Matchers::ContainsSubstring("'patch_shape' is 'triangle'; expected gaussian or wendland"));
    CHECK_THROWS_WITH(proof::loadProof(editedCopy(wendlandFile, "patch_shape wendland\n", "", ".noshape")),
                      Catch::Matchers::ContainsSubstring("'patch_shape' is missing"));

    // A malformed patch width makes the proof invalid, with the reason, rather than a crash.
    proof::InfeasibilityProof bad = p;
    bad.patchGamma = -1.0;
    const auto scene = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/point2d_enclosed_goal.yaml"));
    const scene::SceneChecker checker(scene);
    const proof::ProofVerdict v = proof::verifyProof(bad, [&checker](const double *x) { return !checker.collides(x); });
    CHECK_FALSE(v.valid);
    REQUIRE_FALSE(v.reasons.empty());
    CHECK_THAT(v.reasons.front(), Catch::Matchers::ContainsSubstring("patches malformed"));
}

TEST_CASE("the enclosed room's refused proof is mended by a patch at its free facet, and stays invalid on the twin",
          "[proof][patches][certified]")
{
    // The saved proof's one failure is a chord that cuts a corner of the room (M > 0 there): a
    // patch there raises M, the surface moves out into the wall at that corner only, and the
    // retrace is certified. The rest of the surface is where it was.
    const proof::InfeasibilityProof saved = proof::loadProof(OMPL_INFEAS_CHORD_PROOF);
    const auto s = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/point2d_enclosed_goal.yaml"));
    const scene::SceneChecker checker(s);
    const auto valid = [&checker](const double *q) { return !checker.collides(q); };
    const proof::CertificationModel model = proof::certificationModel(*s);
    const proof::FacetCertification refused = proof::certifyFacets(saved, model);
    REQUIRE(refused.freeFacets > 0);
    REQUIRE_FALSE(refused.complete());
    const proof::PatchSites sites = proof::patchSites(saved, refused);
    REQUIRE(sites.points.size() == refused.freeExamples.size() + refused.uncertifiedExamples.size());
    for (const double v : sites.values)
        CHECK(v > 0.0);  // inside: the chord cuts into the room

    proof::PatchOptions options;
    options.halfWidth = 3.0 * saved.lambda;
    const manifold::RbfFunction patched = proof::addPatches(saved.function(), sites, options);
    REQUIRE(patched.patchCount() >= 1);
    proof::InfeasibilityProof mended = proof::traceFunction(saved, patched);
    CHECK(mended.patchCentres.rows() == patched.patchCount());
    const proof::FacetCertification c = proof::certifyFacets(mended, model);
    CHECK(c.complete());
    mended.level = "certified";
    const proof::ProofVerdict v = proof::verifyProof(mended, valid, model, {});
    CHECK(v.valid);
    CHECK(v.level == "certified");
    // Far from the patch the surface has not moved: most intersection points are the old ones.
    std::size_t same = 0;
    for (std::size_t e = 0; e < mended.edges.size(); ++e)
    {
        const auto at = std::lower_bound(saved.edges.begin(), saved.edges.end(), mended.edges[e]);
        if (at != saved.edges.end() && *at == mended.edges[e])
            ++same;
    }
    CHECK(same >= mended.edges.size() * 3 / 4);

    // With Wendland's bump the surface beyond the patch's support has not moved at all: every
    // intersection point farther than its radius and a fine simplex from every centre is the
    // old one, bit for bit, on the same edge.
    proof::PatchOptions compact = options;
    compact.shape = manifold::PatchShape::Wendland;
    const manifold::RbfFunction bumped = proof::addPatches(saved.function(), sites, compact);
    REQUIRE(bumped.patchCount() >= 1);
    const proof::InfeasibilityProof still = proof::traceFunction(saved, bumped);
    const double reach = 1.0 / std::sqrt(bumped.patchGamma()) + 2.0 * saved.lambda;
    const Eigen::MatrixXd centres = bumped.patchCentres();
    const auto farFromPatches = [&](const double *u) {
        for (Eigen::Index c = 0; c < centres.rows(); ++c)
            if ((Eigen::Map<const Eigen::Vector2d>(u) - centres.row(c).transpose()).norm() <= reach)
                return false;
        return true;
    };
    std::size_t far = 0;
    for (std::size_t e = 0; e < saved.edges.size(); ++e)
    {
        const double *u = saved.points.data() + 2 * e;
        if (!farFromPatches(u))
            continue;
        ++far;
        const auto at = std::lower_bound(still.edges.begin(), still.edges.end(), saved.edges[e]);
        REQUIRE(at != still.edges.end());
        REQUIRE(*at == saved.edges[e]);
        const double *v = still.points.data() + 2 * static_cast<std::size_t>(at - still.edges.begin());
        CHECK(v[0] == u[0]);
        CHECK(v[1] == u[1]);
    }
    CHECK(far >= saved.edges.size() / 2);
    CHECK(proof::certifyFacets(still, model).complete());

    // Soundness: on the open twin the mended proof is invalid at every level.
    const auto open = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/point2d_open_goal.yaml"));
    const scene::SceneChecker openChecker(open);
    const proof::ProofVerdict twin = proof::verifyProof(
        mended, [&openChecker](const double *q) { return !openChecker.collides(q); }, proof::certificationModel(*open),
        {});
    CHECK_FALSE(twin.valid);
}

TEST_CASE("the planner patches a refused proof of the enclosed room instead of shifting its level, and certifies it",
          "[planner][patches][certified]")
{
    // With no shifted levels, a refusal for the room's corner chords is mended by patches of the
    // same training (the shifted-level test above does it with a level instead). As there, PRM's
    // time slices make a run differ under load, and some runs are proven with no refusal at
    // all (in a fresh-clone CI run of 2026-12-21, six seeds in a row): one of twelve runs that
    // patches is asked for, with either target, and with Wendland's bumps.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto s = std::make_shared<const scene::Scene>(scene::loadScene(kScenes + "/point2d_enclosed_goal.yaml"));
    const scene::SceneChecker checker(s);
    const proof::CertificationModel model = proof::certificationModel(*s);
    // Both targets: step times the value (the default), and the band probed in the room's walls;
    // and the value with Wendland's bumps, whose shape the proof must keep.
    const auto [target, shape] = GENERATE(table<std::string, std::string>(
        {{"value", "gaussian"}, {"probe", "gaussian"}, {"value", "wendland"}}));
    INFO("patch_target " << target << ", patch_shape " << shape);
    // Wendland's rounds mend the room's refusals less often (its middle is wider): under a
    // parallel ctest run on the 2-core VM (2026-12-24) one such run patched first at seed 9 and
    // another not within 12; so it gets 24 seeds, the Gaussian ones 12 as before.
    const int seeds = shape == "wendland" ? 24 : 12;
    int patchedProofs = 0;
    for (int seed = 1; seed <= seeds && patchedProofs == 0; ++seed)
    {
        const test_support::CertifiedRoomRun run = test_support::certifiedRun(
            kScenes + "/point2d_enclosed_goal.yaml", seed,
            {{"level_retraces", "0"}, {"patch_rounds", "3"}, {"patch_target", target}, {"patch_shape", shape}});
        const auto &p = run.proof;
        if (!p)
            continue;  // the time limit, under load
        const std::vector<std::string> &outcomes = run.outcomes;
        if (outcomes.back().rfind("patch round ", 0) != 0)
        {
            CHECK(p->patchCentres.rows() == 0);
            continue;
        }
        ++patchedProofs;
        INFO(outcomes.back());
        REQUIRE(outcomes.size() >= 2);
        CHECK(outcomes[outcomes.size() - 2].find("proof not certified") != std::string::npos);
        CHECK(p->patchCentres.rows() > 0);
        // The refusal the patches mended is kept: its vertices hold, its facets do not all.
        REQUIRE(run.refused);
        const proof::ProofVerdict atVertices =
            proof::verifyProof(*run.refused, [&checker](const double *q) { return !checker.collides(q); });
        CHECK(atVertices.valid);
        CHECK_FALSE(proof::certifyFacets(*run.refused, model).complete());
        const proof::ProofVerdict v = proof::verifyProof(*p, [&checker](const double *q) { return !checker.collides(q); },
                                                         model, {});
        CHECK(v.valid);
        CHECK(v.level == "certified");
        // The proof holds the patched function: its start and goal values are that function's.
        const manifold::RbfFunction f = p->function();
        CHECK(f.patchCount() == p->patchCentres.rows());
        CHECK(p->patchShape == (shape == "wendland" ? manifold::PatchShape::Wendland : manifold::PatchShape::Gaussian));
        CHECK(f.value(p->toUnit(p->start)) == p->valueAtStart);
        CHECK(f.value(p->toUnit(p->goal)) == p->valueAtGoal);
    }
    CHECK(patchedProofs == 1);
}

TEST_CASE("patch_rounds, retry_facets, patch_width, patch_target and patch_shape are settable by name and refuse bad values", "[planner][patches]")
{
    auto setup = scene::makeSimpleSetup(kScenes + "/point2d_enclosed_goal.yaml");
    auto planner = std::make_shared<InfeasibilityPRM>(setup->getSpaceInformation());
    CHECK(planner->params().setParam("patch_rounds", "5"));
    CHECK(planner->getPatchRounds() == 5);
    CHECK(planner->getRetryFacets() == 64);
    CHECK(planner->params().setParam("retry_facets", "1000"));
    CHECK(planner->getRetryFacets() == 1000);
    CHECK_THROWS_AS(planner->setRetryFacets(-1), ompl::Exception);
    CHECK_THROWS_AS(planner->setRetryFacets(1001), ompl::Exception);  // more than verify retries
    CHECK(planner->getRetryFacets() == 1000);
    CHECK(planner->params().setParam("patch_width", "2.5"));
    CHECK(planner->getPatchWidth() == 2.5);
    CHECK_THROWS_AS(planner->setPatchRounds(-1), ompl::Exception);
    CHECK_THROWS_AS(planner->setPatchWidth(0.0), ompl::Exception);
    CHECK_THROWS_AS(planner->setPatchWidth(std::nan("")), ompl::Exception);
    CHECK(planner->getPatchTarget() == "value");
    CHECK(planner->params().setParam("patch_target", "probe"));
    CHECK(planner->getPatchTarget() == "probe");
    CHECK_THROWS_AS(planner->setPatchTarget("gradient"), ompl::Exception);
    CHECK(planner->getPatchTarget() == "probe");
    CHECK(planner->getPatchShape() == "gaussian");
    CHECK(planner->params().setParam("patch_shape", "wendland"));
    CHECK(planner->getPatchShape() == "wendland");
    CHECK_THROWS_AS(planner->setPatchShape("box"), ompl::Exception);
    CHECK(planner->getPatchShape() == "wendland");
}
