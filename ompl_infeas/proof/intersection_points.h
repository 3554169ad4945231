#ifndef OMPL_INFEAS_PROOF_INTERSECTION_POINTS_H
#define OMPL_INFEAS_PROOF_INTERSECTION_POINTS_H

/// \file
/// \brief A proof's intersection points computed from its edges and function, as the tracer
/// computes them: what a proof file written without its points (proof_file.h) is read with.

#include <cstddef>
#include <vector>

#include "ompl_infeas/proof/infeasibility_proof.h"

namespace ompl_infeas::proof
{
    /// \brief The crossing of each of \e proof's edges with its function's zero set, in unit
    /// coordinates, \e proof.dimension per edge in edge order: the linear interpolation of the
    /// values at the edge's ends (tracing/crossing.h), each value computed as verifyProof computes
    /// it. An edge whose base lies at the edge key's limits gets NaN coordinates (verifyProof
    /// rejects such an edge before it looks at its point). \e threads: 0 = all.
    std::vector<double> intersectionPoints(const InfeasibilityProof &proof, unsigned threads = 0);

    /// \brief How far (unit coordinates, in any one coordinate) verifyProof lets an intersection
    /// point lie from where its edge and the function put it.
    constexpr double kPointTolerance = 1e-9;

    /// \brief How a proof's points agree with those computed again (intersectionPoints).
    struct PointsAgreement
    {
        std::size_t identical{0};        ///< points equal bit for bit (NaN with NaN)
        std::size_t beyondTolerance{0};  ///< points more than kPointTolerance off in a coordinate
        double largest{0.0};             ///< the largest difference in a coordinate
    };

    /// \brief \e proof's points against \e computed (intersectionPoints(\e proof)); throws
    /// std::invalid_argument when their sizes differ.
    PointsAgreement comparePoints(const InfeasibilityProof &proof, const std::vector<double> &computed);
}  // namespace ompl_infeas::proof

#endif
