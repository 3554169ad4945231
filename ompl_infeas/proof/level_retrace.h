#ifndef OMPL_INFEAS_PROOF_LEVEL_RETRACE_H
#define OMPL_INFEAS_PROOF_LEVEL_RETRACE_H

/// \file
/// \brief A proof's function traced again at a shifted level: how a proof refused at level
/// certified for chords on one side of its surface is mended (planner/level_search.h says which
/// level; docs/planner.md, "Shifted levels").

#include <vector>

#include <Eigen/Core>

#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/infeasibility_proof.h"

namespace ompl_infeas::proof
{
    /// \brief The point reached from \e u (unit coordinates) by Newton steps along \e function's
    /// gradient onto its zero set (at most 30 steps; where the gradient vanishes, where it is).
    Eigen::VectorXd ontoZeroSet(const manifold::ImplicitFunction &function, Eigen::VectorXd u);

    /// \brief \e proof's function replaced by \e function (its bias and patches; the support
    /// vectors must be the proof's), traced again by batch triangulation on the proof's lattice
    /// from the proof's points moved onto the new zero set, with the start and goal values and
    /// the crossing count recomputed. Level vertices; its points are not checked: verifyProof does.
    InfeasibilityProof traceFunction(const InfeasibilityProof &proof, const manifold::RbfFunction &function,
                                     unsigned threads = 0);

    /// \brief traceFunction with \e proof's function, \e shift added to its bias (so its zero set
    /// is the old function's level M = -shift).
    InfeasibilityProof traceShiftedLevel(const InfeasibilityProof &proof, double shift, unsigned threads = 0);

    /// \brief traceFunction with \e proof's own function on a lattice \e divisor times finer (its
    /// lambda, matrix and offset divided by \e divisor, which must be finite and at least 1). The
    /// piecewise-linear surface's chords are then about divisor^2 times shallower, at about
    /// divisor^(N-1) times the edges (docs/planner.md, "Finer lattices").
    InfeasibilityProof traceOnFinerLattice(const InfeasibilityProof &proof, double divisor, unsigned threads = 0);

    /// \brief The proof's function at each of \e certification's failures (its free facet points,
    /// then the centres of its pieces without a witness): what planner/level_search.h decides on.
    std::vector<double> failureValues(const InfeasibilityProof &proof, const FacetCertification &certification);
}  // namespace ompl_infeas::proof

#endif
