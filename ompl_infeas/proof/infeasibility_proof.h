#ifndef OMPL_INFEAS_PROOF_INFEASIBILITY_PROOF_H
#define OMPL_INFEAS_PROOF_INFEASIBILITY_PROOF_H

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ompl_infeas/coxeter/coxeter_triangulation.h"
#include "ompl_infeas/coxeter/edge_key.h"
#include "ompl_infeas/manifold/implicit_function.h"

namespace ompl_infeas::proof
{
    /// \brief A claim that no path joins start and goal: a closed piecewise-linear surface,
    /// traced on a Coxeter triangulation from a learned manifold, that separates them and whose
    /// every vertex (intersection point) is invalid. Coordinates are those of the unit cube of
    /// the joint limits (configuration q = lower + u * width).
    struct InfeasibilityProof
    {
        int dimension{0};
        /// \brief The unit cube's map: q = lower + u .* width.
        Eigen::VectorXd lower, width;
        /// \brief The manifold M(u) = sum_i a_i exp(-gamma |u - x_i|^2) + bias (one row per x_i).
        Eigen::MatrixXd supportVectors;
        Eigen::VectorXd coefficients;
        double gamma{0.0};
        double bias{0.0};
        /// \brief The fine triangulation (lambda times GUDHI's A~n matrix, and its offset), and
        /// the subdivision factor k it was reached with.
        double lambda{0.0};
        int k{1};
        Eigen::MatrixXd matrix;
        Eigen::VectorXd offset;
        /// \brief Traced fine edges (sorted keys) and their intersection points (row-major, unit).
        std::vector<coxeter::EdgeKey> edges;
        std::vector<double> points;
        /// \brief Start and goal (configuration coordinates) and M there (unit coordinates).
        Eigen::VectorXd start, goal;
        double valueAtStart{0.0}, valueAtGoal{0.0};
        /// \brief Which roadmap component was the inner class (M > 0): "start" or "goal".
        std::string innerSide;
        /// \brief Lattice edges of the start-to-goal path that are traced (odd: separated).
        int crossings{0};
        /// \brief Solve cycles and samples that led to it.
        int cycles{0};

        manifold::RbfFunction function() const;
        coxeter::CoxeterTriangulation triangulation() const;
        Eigen::VectorXd toConfiguration(const double *unitPoint) const;
        Eigen::VectorXd toUnit(const Eigen::VectorXd &q) const;
    };

    /// \brief The verdict of verifyProof: valid or not, the level reached, and why.
    struct ProofVerdict
    {
        bool valid{false};
        /// \brief "vertices" (the paper's level: every intersection point invalid), or "none".
        std::string level{"none"};
        std::vector<std::string> reasons;
        std::size_t edgesChecked{0};
        std::size_t pointsInvalid{0};
    };

    /// \brief Configuration validity as the proof's checker sees it: true when q is valid.
    using ValidityFunction = std::function<bool(const double *q)>;

    /// \brief Re-checks a proof from scratch in double precision, sharing nothing with the planner
    /// but the function evaluation: structure; each edge's end values cross and its point lies
    /// on it; every point invalid under \e isValid; the surface closed (every fine 2-simplex
    /// coface of a traced edge has its crossing edges traced, except beyond one simplex outside
    /// the unit cube); start and goal separated (odd crossing count, and M(start) M(goal) < 0).
    ProofVerdict verifyProof(const InfeasibilityProof &proof, const ValidityFunction &isValid);
}  // namespace ompl_infeas::proof

#endif
