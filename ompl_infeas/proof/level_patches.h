#ifndef OMPL_INFEAS_PROOF_LEVEL_PATCHES_H
#define OMPL_INFEAS_PROOF_LEVEL_PATCHES_H

/// \file
/// \brief Local patches of a traced level: narrow Gaussian bumps added to the function at the
/// failures certification found, so that the surface moves there and nowhere else.
///
/// Why: on the Schunk scenes no single level of one training is certified. Its failures lie on
/// both sides of the surface in different places, and the band of collision between the two free
/// spaces is thinner than the level search can thread with one shift for the whole surface
/// (docs/planner.md, "Local patches"). A patch shifts the level near one failure only: where the
/// failure's value says the surface cut into the free space on the inner side (M > 0 there), the
/// patch raises M, moving the surface outward, as a shift does, and lowers it for the other side.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/infeasibility_proof.h"

namespace ompl_infeas::proof
{
    /// \brief How patches are placed and sized.
    struct PatchOptions
    {
        /// Half-value width of each bump (unit coordinates): the bump is 1/2 at this distance.
        /// The planner takes a few fine simplices (patch_width times lambda).
        double halfWidth{0.05};
        /// The bump (manifold/function_views.h). Wendland's is zero beyond about 4.4 half-widths
        /// in 6 dimensions, so a patch leaves the rest of the surface exactly where it was;
        /// a Gaussian's tails move every vertex a little.
        manifold::PatchShape shape{manifold::PatchShape::Gaussian};
        /// Each patch raises (or lowers) the function at its centre by step times the failure's
        /// depth there, as planner/level_search.h's shift does for the whole surface.
        double step{1.5};
        /// Failures closer than this many half-widths to a centre already placed share its patch
        /// (the deepest of them places it), so that the bumps' interpolation stays well posed.
        double spacing{1.0};
    };

    /// \brief Where a round of patches goes: the failures' unit coordinates and the traced
    /// function's values there.
    struct PatchSites
    {
        std::vector<Eigen::VectorXd> points;
        std::vector<double> values;
        /// Empty: each patch changes the function at its site by step times its value there.
        /// Otherwise the change each site asks for, whatever the step (proof/patch_probe.h).
        std::vector<double> changes;
    };

    /// \brief The failures of \e certification (free facet points, then centres of pieces
    /// without a witness) in \e proof's unit coordinates, with the proof's function there.
    PatchSites patchSites(const InfeasibilityProof &proof, const FacetCertification &certification);

    /// \brief Sites at \e points (unit coordinates), with \e function's values there, each asking
    /// it to change by \e change (sites.changes): the free vertices of a shifted level that a
    /// pull-back round takes back toward M = 0 (proof/patch_rounds.h), wherever they were found.
    PatchSites sitesAsking(std::vector<Eigen::VectorXd> points, const manifold::RbfFunction &function, double change);

    /// \brief The free vertices of \e proof (intersection points that \e isValid accepts, in
    /// configuration coordinates), the first \e most of them, in unit coordinates, each asking
    /// the function to change by \e change (sites.changes).
    ///
    /// Why: a shifted level that meets free space does so at a few vertices where the band of
    /// collision is thin (the Schunk key's M = -0.33 at one vertex, RESULTS.md); a change of minus
    /// the shift there takes the surface back toward the unshifted level near them only, where
    /// the unshifted level's vertices all collided.
    PatchSites freeVertexSites(const InfeasibilityProof &proof, const ValidityFunction &isValid, double change,
                               std::size_t most);

    /// \brief \e sites (a patched surface's free vertices) asking each for \e share of the change
    /// from \e before to \e patched there to be undone: share * (before(u) - patched(u)) at u.
    ///
    /// Why: a patch round whose vertices meet free space moved the surface too far near those
    /// vertices; the surface before it cut into free space on the other side (its failures). The
    /// band of collision lies between the two there, so a step back by half of the round's change,
    /// near those vertices only, bisects it, as the level search bisects the shifts.
    PatchSites stepBackSites(PatchSites sites, const manifold::RbfFunction &before, const manifold::RbfFunction &patched,
                             double share);

    /// \brief The width (RbfView::patchGamma) of a bump of \e shape in \e dimension that is 1/2
    /// at distance \e halfWidth from its centre.
    double patchGammaFor(manifold::PatchShape shape, int dimension, double halfWidth);

    /// \brief \e function plus one round of patches at \e sites (sites whose change, step times
    /// the value or sites.changes, is exactly 0 give no direction and are skipped). Centres are
    /// the deepest sites at least spacing * halfWidth apart; their coefficients solve for the chosen change at every centre
    /// at once (the bumps overlap). Returns \e function unchanged when no site qualifies.
    manifold::RbfFunction addPatches(const manifold::RbfFunction &function, const PatchSites &sites,
                                     const PatchOptions &options);
}  // namespace ompl_infeas::proof

#endif
