#ifndef OMPL_INFEAS_PROOF_PATCH_ROUNDS_H
#define OMPL_INFEAS_PROOF_PATCH_ROUNDS_H

/// \file
/// \brief The rules by which rounds of local patches go on, shared by the planner and
/// `ompl_infeas certify`: each round patches the refused surface that left the least to mend so
/// far, and the rounds end at the first one that is certified, that is not refused (the caller
/// stopped, or its vertices met free space at too many), or that leaves no fewer failures than
/// the best before, tried again with half of its change while each half leaves fewer than the
/// try before it (up to mostHalvings times). A round whose vertices met free
/// space at a few steps back there, halfway toward the surface it patched, and all the way once a
/// half meets no fewer (stepBackSites). Pull-back rounds do the same from a shifted level that
/// met free space at a few vertices.
///
/// Why one rule: the Schunk shelf's failures fell round after round from the best surface, and
/// the ball's patches from its level with the fewest failures made things worse at once
/// (benchmarks/RESULTS.md). The planner and the command used to hold two copies of this loop.

#include <algorithm>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/level_patches.h"

namespace ompl_infeas::proof
{
    /// \brief A refused surface to patch from: its function, certification's failures on it
    /// (patchSites) and that certification, which the next round must beat (fewerFailures).
    struct PatchStart
    {
        manifold::RbfFunction function;
        PatchSites sites;
        FacetCertification certification;
    };

    /// \brief What tracing and certifying one patched function gave.
    struct PatchRoundResult
    {
        PatchRoundResult() = default;
        PatchRoundResult(bool isCertified, std::optional<PatchStart> refusal,
                         std::optional<PatchSites> freeAt = std::nullopt)
          : certified(isCertified), refused(std::move(refusal)), freeVertices(std::move(freeAt))
        {
        }

        /// The patched surface is certified: the rounds end in success.
        bool certified{false};
        /// Certification refused it: its failures, from which the next round may go on. Empty and
        /// not certified: the rounds end (another outcome, or the caller stopped), unless
        /// freeVertices holds a few for a step back or a pull-back round.
        std::optional<PatchStart> refused;
        /// Its vertices met free space, at these few (freeVertexSites, each asking for the change
        /// that takes a shifted level back toward M = 0): what runPullBackRounds goes on from, and
        /// where runPatchRounds steps back (its own changes). Empty when there were none or too many.
        std::optional<PatchSites> freeVertices;
    };

    /// \brief The share of a patch round's change that a step back undoes at the free vertices
    /// the round met (stepBackSites): a half bisects the band between the two surfaces.
    ///
    /// Why all of it after a step back that met no fewer: on the Schunk key (seed-1 CPU proof,
    /// 2026-12-24) the halves took the free vertices from 59 to 1 and from 102 to 1, and then a
    /// half at the last left its vertex free (the same edge count): half of the round's change
    /// there moved it by almost nothing. (Not because the Gaussian's far tails had moved it: with
    /// Wendland patches, zero beyond their support, the last vertex stays free too;
    /// benchmarks/RESULTS.md, "Wendland patches on the Schunk key".)
    constexpr double stepBackShare = 0.5;

    /// \brief How many times a round that leaves no fewer failures is halved (runPatchRounds): the
    /// last try asks for 1/8 of the first one's change.
    ///
    /// Why more than once: on the Schunk key (seed-1 CPU proof, 2026-12-24) round 2 left 6 facets
    /// without a witness, round 3's patch there made 790 failures and its half 264: the failures
    /// fell with the change, so the change that mends the six may be smaller still.
    constexpr int mostHalvings = 3;

    /// \brief A shifted level that met free space at more vertices than this is not pulled back:
    /// it went too far in too many places for local patches.
    constexpr std::size_t mostPulledBackVertices = 256;

    /// \brief A shifted level whose vertices met free space at a few \e sites: its function, and
    /// sites that ask for the change that takes it back toward M = 0 there (freeVertexSites).
    struct Overshoot
    {
        manifold::RbfFunction function;
        PatchSites sites;
        /// The level's shift (its zero set is the learned M = -shift): the patches' change is
        /// minus this.
        double shift{0.0};
    };

    namespace detail
    {
        /// \brief One round's patched function and what tracing it gave.
        struct TracedRound
        {
            manifold::RbfFunction patched;
            PatchRoundResult result;
        };

        /// \brief \e function plus patches at \e sites, traced by traceRound as round \e round; empty
        /// when the sites add no patch (no direction at any of them), and nothing is traced.
        template <class TraceRound>
        std::optional<TracedRound> traceRoundAt(const manifold::RbfFunction &function, const PatchSites &sites,
                                                const PatchOptions &options, int round, TraceRound &traceRound)
        {
            manifold::RbfFunction patched = addPatches(function, sites, options);
            if (patched.patchCount() == function.patchCount())
                return std::nullopt;
            PatchRoundResult result = traceRound(static_cast<const manifold::RbfFunction &>(patched), round);
            return TracedRound{std::move(patched), std::move(result)};
        }

        /// \brief Sorts \e items by \e less (stable), then calls begin(item) and run(item) for each
        /// in turn until run says certified (returns its index) or begin says stop (returns -1).
        template <class Item, class Less, class Begin, class Run>
        int firstCertified(std::vector<Item> &items, int rounds, Less less, Begin &begin, Run run)
        {
            std::stable_sort(items.begin(), items.end(), less);
            for (std::size_t k = 0; rounds > 0 && k < items.size(); ++k)
            {
                if (!begin(static_cast<const Item &>(items[k])))
                    return -1;
                if (run(items[k]))
                    return static_cast<int>(k);
            }
            return -1;
        }
    }  // namespace detail

    /// \brief \e sites asking for half the change each asked for (step times its value, or its
    /// change): the same centres, since the deepest stay the deepest.
    inline PatchSites halvedSites(PatchSites sites)
    {
        for (double &v : sites.values)
            v *= 0.5;
        for (double &c : sites.changes)
            c *= 0.5;
        return sites;
    }

    /// \brief Up to \e rounds rounds of patches from \e from. Each round adds patches at the
    /// best surface's failures (addPatches with \e options) and calls
    /// traceRound(const manifold::RbfFunction &patched, int round) -> PatchRoundResult.
    /// A round refused with no fewer failures than the best surface (after its step backs, if any)
    /// is tried once more from that surface with half of its change (halvedSites); while each such
    /// retry leaves fewer than the try before it, though no fewer than the best, it is halved
    /// again, up to mostHalvings times; otherwise the rounds end.
    /// A round whose vertices met free space at a few steps back there (stepBackSites, from the
    /// best surface, stepBackShare), again while each step back meets fewer; one that meets no
    /// fewer is followed by one step back that undoes all of the change at its free vertices, and
    /// the step backs go on from there while each meets fewer. Each step back is a round.
    /// Returns true when a round is certified; false when the rounds end otherwise, including a
    /// round whose failures or free vertices give no patch to add.
    template <class TraceRound>
    bool runPatchRounds(PatchStart from, int rounds, const PatchOptions &options, TraceRound &&traceRound)
    {
        int halvings = 0;  // how often from.sites have been halved since from became the best
        // The certification of the last try from `from` that did not beat it: a halved try must
        // beat this to be halved again.
        std::optional<FacetCertification> lastTry;
        for (int round = 1; round <= rounds; ++round)
        {
            std::optional<detail::TracedRound> traced =
                detail::traceRoundAt(from.function, from.sites, options, round, traceRound);
            if (!traced || traced->result.certified)
                return traced.has_value();
            std::size_t leastFree = static_cast<std::size_t>(-1);
            double share = stepBackShare;
            while (!traced->result.refused && traced->result.freeVertices && round < rounds)
            {
                const std::size_t count = traced->result.freeVertices->points.size();
                if (count >= leastFree)
                {
                    // Where the round changed the function by little, a part of that change
                    // moves the vertex back by less: undo all of the change there, once.
                    if (share >= 1.0)
                        break;
                    share = 1.0;
                }
                leastFree = std::min(leastFree, count);
                const PatchSites back =
                    stepBackSites(std::move(*traced->result.freeVertices), from.function, traced->patched, share);
                std::optional<detail::TracedRound> stepped =
                    detail::traceRoundAt(traced->patched, back, options, ++round, traceRound);
                if (!stepped || stepped->result.certified)
                    return stepped.has_value();
                traced = std::move(stepped);
            }
            std::optional<PatchStart> &refused = traced->result.refused;
            if (!refused)
                return false;
            if (fewerFailures(refused->certification, from.certification))
            {
                from = std::move(*refused);
                halvings = 0;
                lastTry.reset();
                continue;
            }
            // Why half: on the Schunk key (2026-12-24) round 2 left 6 facets without a witness
            // of 101 million, and round 3's one patch there made 790 failures, most of them
            // free on the other side: the band of collision was thinner than the change.
            // A round whose step backs ended no better is halved too: they undid its change at
            // its free vertices only (the key's seed-1 GPU run, 2026-12-24: round 2 met free space
            // at 7, and its step back left 1,416 failures where round 1 had left 729).
            if (halvings >= mostHalvings ||
                (lastTry && !fewerFailures(refused->certification, *lastTry)))
                return false;
            lastTry = refused->certification;
            from.sites = halvedSites(std::move(from.sites));
            ++halvings;
        }
        return false;
    }

    /// \brief Up to \e rounds rounds of patches at the free vertices of \e from, each round at the
    /// free vertices the last one met, while each meets fewer; traceRound is runPatchRounds's.
    /// A round refused for its facets goes on with patch rounds at its failures (runPatchRounds,
    /// with \e rounds of its own). Returns true when a round is certified.
    ///
    /// Why: where the band of collision is thin, the level search's shifts meet the free space
    /// on the other side at a few vertices before the chords of M = 0 are out of the free pocket
    /// (the Schunk key, RESULTS.md); the shifted level, taken back to M = 0 near those vertices
    /// only, can hold both.
    template <class TraceRound>
    bool runPullBackRounds(Overshoot from, int rounds, const PatchOptions &options, TraceRound &&traceRound)
    {
        std::size_t best = from.sites.points.size();
        for (int round = 1; round <= rounds; ++round)
        {
            std::optional<detail::TracedRound> traced =
                detail::traceRoundAt(from.function, from.sites, options, round, traceRound);
            if (!traced || traced->result.certified)
                return traced.has_value();
            PatchRoundResult &result = traced->result;
            if (result.refused)
                return runPatchRounds(std::move(*result.refused), rounds, options, traceRound);
            if (!result.freeVertices || result.freeVertices->points.size() >= best)
                return false;
            best = result.freeVertices->points.size();
            from.function = std::move(traced->patched);
            from.sites = std::move(*result.freeVertices);
        }
        return false;
    }

    /// \brief Patch rounds (runPatchRounds) from each of \e refusals in turn, the one that left the
    /// least to mend first (fewerFailures, stable), until one is certified. \e Refusal is any type
    /// with a PatchStart member \c start; begin(const Refusal &) is called before the rounds from
    /// each and may return false to stop (the caller's time is up). Returns the index, in the
    /// sorted \e refusals, of the one whose rounds were certified, or -1.
    ///
    /// Why each in turn: a patch wants room beyond its failures, and the level with the fewest
    /// failures can be the one closest to the free space on the other side (the Schunk ball's and
    /// the 5-D cup's, benchmarks/RESULTS.md).
    template <class Refusal, class Begin, class TraceRound>
    int patchFromEach(std::vector<Refusal> &refusals, int rounds, const PatchOptions &options, Begin &&begin,
                      TraceRound &&traceRound)
    {
        const auto fewer = [](const Refusal &a, const Refusal &b) {
            return fewerFailures(a.start.certification, b.start.certification);
        };
        return detail::firstCertified(refusals, rounds, fewer, begin, [&](const Refusal &r) {
            return runPatchRounds(r.start, rounds, options, traceRound);
        });
    }

    /// \brief Pull-back rounds (runPullBackRounds) from each of \e overshoots in turn, the one
    /// with the fewest free vertices first (stable), until one is certified; begin as patchFromEach's.
    /// Returns the index, in the sorted \e overshoots, of the one certified, or -1.
    template <class Begin, class TraceRound>
    int pullBackEach(std::vector<Overshoot> &overshoots, int rounds, const PatchOptions &options, Begin &&begin,
                     TraceRound &&traceRound)
    {
        const auto fewerFree = [](const Overshoot &a, const Overshoot &b) {
            return a.sites.points.size() < b.sites.points.size();
        };
        return detail::firstCertified(overshoots, rounds, fewerFree, begin, [&](const Overshoot &o) {
            return runPullBackRounds(o, rounds, options, traceRound);
        });
    }
}  // namespace ompl_infeas::proof

#endif
