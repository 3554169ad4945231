#ifndef OMPL_INFEAS_PROOF_CERTIFICATION_TABLES_H
#define OMPL_INFEAS_PROOF_CERTIFICATION_TABLES_H

/// \file
/// \brief What facet certification examines facets with, as plain arrays, and the interface of
/// an examiner of batches of facets (the CUDA backend's). Light, for the kernels' host code.

#include <cstddef>
#include <functional>
#include <vector>

#include "ompl_infeas/proof/piece_certifier.h"
#include "ompl_infeas/scene/kinematic_chain.h"

namespace ompl_infeas::proof
{
    /// \brief What the examination of facets reads for one certification, as plain arrays: the
    /// settings, the proof's box, the joint limits and the spheres' speed and curvature bounds.
    /// The CPU walks facets over these; a device examiner (cuda::DeviceFacetCertifier) copies
    /// them, so that both examine every facet alike (proof/piece_certifier.h).
    struct CertificationTables
    {
        int dimension{0};
        PieceSettings settings{};
        scene::SceneView<double> view{};
        std::vector<double> proofLower, proofWidth, lower, upper, travel;
        std::vector<double> unitSpeed;  // per sphere, per joint: centre speed per unit-cube step
        std::vector<double> curvature;  // per sphere, N x N: sphereCurvatureBounds in joint units
    };

    /// \brief The examination's view of \e tables for dimension N, on the host (pointers into
    /// \e tables, which must outlive it).
    template <int N>
    PieceGeometry<N> pieceGeometry(const CertificationTables &tables)
    {
        PieceGeometry<N> g{};
        g.view = tables.view;
        for (int i = 0; i < N; ++i)
        {
            g.proofLower[i] = tables.proofLower[i];
            g.proofWidth[i] = tables.proofWidth[i];
            g.lower[i] = tables.lower[i];
            g.upper[i] = tables.upper[i];
            g.travel[i] = tables.travel[i];
        }
        g.unitSpeed = tables.unitSpeed.data();
        g.curvature = tables.curvature.data();
        return g;
    }

    /// \brief The CPU's stack of pieces for walkFacet: it grows as the walk needs, so it never
    /// overflows.
    template <int N>
    struct GrowingPieceStack
    {
        std::vector<Piece<N>> items;
        bool push(const Piece<N> &p)
        {
            items.push_back(p);
            return true;
        }
        Piece<N> pop()
        {
            const Piece<N> p = items.back();
            items.pop_back();
            return p;
        }
        bool empty() const
        {
            return items.empty();
        }
        unsigned long long size() const
        {
            return items.size();
        }
    };

    /// \brief Examines \e count facets, each an N-simplex as SimplexValues lays it out ((N + 1) x N
    /// unit coordinates, then M's N + 1 values), and writes one FacetPrecheck each. Called from
    /// the certification's worker threads, concurrently; throws on failure.
    using FacetBatchExaminer = std::function<void(const double *simplices, std::size_t count, FacetPrecheck *out)>;
}  // namespace ompl_infeas::proof

#endif
