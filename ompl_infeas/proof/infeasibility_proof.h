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
        /// \brief The manifold M(u) = sum_i a_i exp(-gamma |u - x_i|^2) + bias (one row per x_i), plus
        /// the patches below.
        Eigen::MatrixXd supportVectors;
        Eigen::VectorXd coefficients;
        double gamma{0.0};
        double bias{0.0};
        /// \brief Local patches added to M, sum_j c_j phi(|u - p_j|) with bumps phi of width
        /// patchGamma and shape patchShape (manifold/function_views.h; one row per p_j; none for a
        /// proof of the learned function or one of its levels; proof/level_patches.h).
        Eigen::MatrixXd patchCentres;
        Eigen::VectorXd patchCoefficients;
        double patchGamma{0.0};
        manifold::PatchShape patchShape{manifold::PatchShape::Gaussian};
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
        /// \brief The level it claims: "vertices" (every intersection point invalid, the
        /// paper's level) or "certified" (every point of the surface invalid under the scene's
        /// sphere model; proof/facet_certification.h). verifyProof checks the claim.
        std::string level{"vertices"};
        /// \brief Active joints of the scene that the proof holds at their start values, by name
        /// (scene/inert_joints.h): joints that move no collision geometry, so that the proof is
        /// one of the other joints' problem. verify checks that each is inert in the scene.
        std::vector<std::string> heldJoints;

        manifold::RbfFunction function() const;
        coxeter::CoxeterTriangulation triangulation() const;
        Eigen::VectorXd toConfiguration(const double *unitPoint) const;
        Eigen::VectorXd toUnit(const Eigen::VectorXd &q) const;
    };

    /// \brief Is \e level one a proof can claim: "vertices" or "certified"?
    inline bool isProofLevel(const std::string &level)
    {
        return level == "vertices" || level == "certified";
    }

    /// \brief The verdict of verifyProof: valid or not, the level reached, and why.
    struct ProofVerdict
    {
        bool valid{false};
        /// \brief "certified" (every point of the surface invalid), "vertices" (the paper's
        /// level: every intersection point invalid), or "none".
        std::string level{"none"};
        /// \brief Why the proof is invalid (empty when valid).
        std::vector<std::string> reasons;
        /// \brief What was checked beyond the reasons: the facet certification's outcome.
        std::vector<std::string> notes;
        std::size_t edgesChecked{0};
        std::size_t pointsInvalid{0};
        /// \brief Facets of the surface and how many were certified (0, 0 when not certified).
        std::size_t facets{0}, facetsCertified{0};
    };

    struct CertificationModel;
    struct CertificationOptions;

    /// \brief Configuration validity as the proof's checker sees it: true when q is valid.
    using ValidityFunction = std::function<bool(const double *q)>;

    /// \brief Re-checks a proof from scratch in double precision, sharing nothing with the planner
    /// but the function evaluation: structure; each edge's end values cross and its point lies
    /// on it; every point invalid under \e isValid; the surface closed (every fine 2-simplex
    /// coface of a traced edge has its crossing edges traced, except beyond one simplex outside
    /// the unit cube); start and goal separated (odd crossing count, and M(start) M(goal) < 0).
    /// A proof that claims level certified is invalid here: that claim needs the scene's model
    /// (the overload below).
    ProofVerdict verifyProof(const InfeasibilityProof &proof, const ValidityFunction &isValid);

    /// \brief verifyProof, then, when the proof holds at level vertices, certifyFacets with the
    /// scene's sphere model: level "certified" when every facet is certified. A proof that claims
    /// certified and is not is invalid; one that claims vertices reaches whichever it reaches.
    /// Whatever \e options says, the facets without a witness are retried when there are at most
    /// kMostRetryFacets of them (and a bounded examination goes on past that many failures), so
    /// that what certify or the planner certified with any retry budget they allow is certified
    /// here too.
    ProofVerdict verifyProof(const InfeasibilityProof &proof, const ValidityFunction &isValid,
                             const CertificationModel &model, const CertificationOptions &options);
}  // namespace ompl_infeas::proof

#endif
