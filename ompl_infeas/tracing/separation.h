#ifndef OMPL_INFEAS_TRACING_SEPARATION_H
#define OMPL_INFEAS_TRACING_SEPARATION_H

#include <vector>

#include <Eigen/Core>

#include "ompl_infeas/coxeter/coxeter_triangulation.h"
#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/manifold/implicit_function.h"

namespace ompl_infeas::tracing
{
    /// \brief How a path from start to goal meets a traced surface.
    struct Separation
    {
        /// \brief False when the count is not decisive (start or goal on the surface, a path
        /// vertex with M exactly 0, or a point that cannot be located).
        bool decided{false};
        /// \brief Traced edges the path crosses; odd means start and goal are on different sides.
        int crossings{0};
        /// \brief True when the lattice path would have more than kMaxSeparationSteps steps (then
        /// not decided): a damaged or crafted triangulation, not one the planner makes.
        bool pathTooLong{false};

        bool separated() const
        {
            return decided && crossings % 2 == 1;
        }
    };

    /// \brief The longest lattice path countCrossings walks. The planner's lattices are at
    /// lambda >= 0.002 over the unit cube, a few thousand steps from start to goal at most; a
    /// proof file whose lambda or matrix puts them a billion steps apart would otherwise take
    /// hours to check.
    constexpr long long kMaxSeparationSteps = 1'000'000;

    /// \brief Counts, mod 2 exactly, how often a path from \e start to \e goal crosses the
    /// piecewise-linear surface of the traced (sorted) \e edges: the surface is the zero set of
    /// the linear interpolant L of M over the fine simplices that hold traced edges.
    ///
    /// The path runs straight from start to a vertex v_s of its simplex where M has the sign of
    /// L(start) (L is linear there, so that piece crosses nothing), then along lattice edges
    /// (v, v +- e_i) axis by axis to the matching vertex v_g of the goal's simplex, then straight
    /// to the goal. A lattice edge meets the surface exactly when it is a traced edge. For a
    /// closed traced surface (no boundary inside the bounds) the parity is the same for every
    /// path inside the bounds, so an odd count proves that every path from start to goal meets
    /// the traced surface, whatever other pieces M = 0 has.
    Separation countCrossings(const manifold::ImplicitFunction &function,
                              const coxeter::CoxeterTriangulation &triangulation,
                              const std::vector<coxeter::EdgeKey> &edges, const Eigen::VectorXd &start,
                              const Eigen::VectorXd &goal);
}  // namespace ompl_infeas::tracing

#endif
