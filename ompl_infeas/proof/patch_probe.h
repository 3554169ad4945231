#ifndef OMPL_INFEAS_PROOF_PATCH_PROBE_H
#define OMPL_INFEAS_PROOF_PATCH_PROBE_H

/// \file
/// \brief Patch targets probed in the scene: for each failure site, where along the function's
/// gradient the band of collision lies, so that its patch moves the surface to the band's middle.
///
/// Why: a patch sized by the function's own value at a failure (proof/level_patches.h) mends a
/// chord, where the traced interpolant and the function disagree. Where the function's own zero
/// set passes through free space (the Schunk key's failures, RESULTS.md "Finer lattices"), that
/// value is the interpolation error, about zero and of either sign, and says nothing of where the
/// collision is. The scene does: along the normal line through the site, the nearest run of
/// colliding configurations is where the surface should go (docs/planner.md, "Local patches").

#include <functional>

#include <Eigen/Core>

#include "ompl_infeas/manifold/implicit_function.h"
#include "ompl_infeas/proof/level_patches.h"

namespace ompl_infeas::proof
{
    /// \brief How far and how finely the normal line through a site is probed (unit coordinates).
    struct ProbeOptions
    {
        double reach{0.05};
        double spacing{0.0025};
        /// The most a site's target moves the surface (unit distance): a patch narrower than
        /// its move makes a spike, not a shift, so larger moves are left to later rounds.
        double maxMove{0.05};
    };

    /// \brief The probe of the planner and `ompl_infeas certify` on a lattice of step \e lambda
    /// with patches \e patchWidth fine simplices wide: 8 simplices either way, at a quarter of
    /// one, each move at most a patch's width.
    inline ProbeOptions probeOptionsFor(double lambda, double patchWidth)
    {
        ProbeOptions options;
        options.reach = 8.0 * lambda;
        options.spacing = 0.25 * lambda;
        options.maxMove = patchWidth * lambda;
        return options;
    }

    /// \brief True where a configuration, in the unit cube's coordinates, is in collision. Points
    /// outside the cube are beyond the joint limits and count as in collision without a call.
    using UnitCollision = std::function<bool(const Eigen::VectorXd &unitPoint)>;

    /// \brief Fills sites.changes: for each site p, with u the unit gradient of \e function there,
    /// the points p + t u for t in [-reach, reach] at \e spacing are checked; the run of colliding
    /// ones that holds p, or else the nearest (the thicker on a tie), gives the band, and the
    /// change is the one that moves the zero set, to first order, to the band's middle t*:
    /// -(M(p) + |grad M(p)| t*), with t* clamped to [-maxMove, maxMove]. A run cut off by the
    /// reach is taken as far as it was probed. A site with no collision on its line, or no
    /// gradient, gets 0 (no patch).
    void probePatchTargets(PatchSites &sites, const manifold::RbfFunction &function, const UnitCollision &collides,
                           const ProbeOptions &options);
}  // namespace ompl_infeas::proof

#endif
