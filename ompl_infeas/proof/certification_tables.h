#ifndef OMPL_INFEAS_PROOF_CERTIFICATION_TABLES_H
#define OMPL_INFEAS_PROOF_CERTIFICATION_TABLES_H

/// \file
/// \brief What facet certification examines facets with, as plain arrays, and the interface of
/// an examiner of batches of facets (the CUDA backend's). Light, for the kernels' host code.

#include <cstddef>
#include <functional>
#include <vector>

#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/coxeter/lattice_map.h"
#include "ompl_infeas/manifold/function_views.h"
#include "ompl_infeas/proof/edge_precheck.h"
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

    /// \brief What an edge examiner reads of the proof's surface: M (a view of the proof's
    /// function, valid while the certification runs), the lattice map, and the sorted traced
    /// edges (the proof's own array).
    struct SurfaceTables
    {
        int dimension{0};
        manifold::RbfView function{};
        std::vector<double> matrix, inverse, offset;  // coxeter::LatticeMap's arrays
        const coxeter::EdgeKey *edges{nullptr};
        std::size_t edgeCount{0};
    };

    /// \brief The lattice map of \e surface for dimension N.
    template <int N>
    coxeter::LatticeMap<N> latticeMapOf(const SurfaceTables &surface)
    {
        coxeter::LatticeMap<N> map{};
        for (int i = 0; i < N * N; ++i)
        {
            map.matrix[i] = surface.matrix[i];
            map.inverse[i] = surface.inverse[i];
        }
        for (int i = 0; i < N; ++i)
            map.offset[i] = surface.offset[i];
        return map;
    }

    /// \brief Examines the traced edges first .. first + count - 1 whose index is a multiple of
    /// \e stride, each with all the facets it owns (proof::precheckEdge), and writes one
    /// EdgePrecheck per edge of the range (the others' as not examined, certified 0). Called from the
    /// certification's worker threads, concurrently; throws on failure.
    using EdgeBatchExaminer =
        std::function<void(std::size_t first, std::size_t count, std::size_t stride, EdgePrecheck *out)>;
}  // namespace ompl_infeas::proof

#endif
