#ifndef OMPL_INFEAS_PROOF_FACET_CERTIFICATION_H
#define OMPL_INFEAS_PROOF_FACET_CERTIFICATION_H

/// \file
/// \brief The certified level of a proof: every configuration on the traced piecewise-linear
/// surface, not only its vertices, is invalid under the scene's sphere model.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ompl_infeas/proof/infeasibility_proof.h"
#include "ompl_infeas/proof/certification_tables.h"
#include "ompl_infeas/scene/scene.h"

namespace ompl_infeas::proof
{
    /// \brief What certification needs to know of the problem: the robot's sphere model and
    /// obstacles (a view, valid while its scene lives) and the joint limits, outside which every
    /// configuration is invalid. Only a scene's problem has one; a plain validity checker's does not.
    struct CertificationModel
    {
        scene::SceneView<double> view{};
        Eigen::VectorXd lower, upper;
        /// How far (world units) a sphere of the problem may lie from where \e view places it:
        /// certification's margins cover it on top of CertificationOptions::slack. The scene's
        /// heldSphereSlack: twice a held joint's sphere-to-axis distance; 0 for a scene as loaded.
        double sphereSlack{0.0};
    };

    /// \brief The model of a loaded scene (a view of it: keep the scene alive and unchanged).
    CertificationModel certificationModel(const scene::Scene &scene);

    /// \brief The most facets without a witness that certify's --retry-facets and the planner's
    /// retry_facets may retry, and that verifyProof always retries: so every proof certified with
    /// a budget those allow is certified by verify too (the retry only adds pieces, so it never
    /// certifies what the first pass found free, and a larger budget is as sound).
    constexpr std::size_t kMostRetryFacets = 1000;

    /// \brief Settings of certifyFacets.
    struct CertificationOptions
    {
        /// Bisections of a fine simplex (the surface inside it unchanged) before a piece whose
        /// witness margins do not cover it counts as uncertified.
        int maxDepth{64};
        /// Pieces one facet may be split into before it counts as uncertified (bisection
        /// doubles them per level: without a cap one facet of a 5-D proof can take minutes).
        /// With the first-order test almost every facet needs one piece; the few that need
        /// more get them (benchmarks/RESULTS.md, "Certification").
        std::size_t maxPiecesPerFacet{4096};
        /// When a complete certification (none left unexamined) has at most this many facets
        /// without a witness, those facets are examined again with retryPiecesPerFacet pieces
        /// each, whether or not other facets have a free point: a surface that close to certified
        /// is worth the time, and the patch rounds then place patches only at the facets that
        /// still fail; one with many such facets is not worth it (0: never). The verdict does not
        /// depend on the thread count: the facets retried are all the uncertified ones.
        std::size_t retryFacets{64};
        std::size_t retryPiecesPerFacet{65536};
        /// Examine only the facets owned by every edgeStride-th traced edge (each facet is owned
        /// by its smallest traced crossing edge): a sample of the surface, for benchmarks. A
        /// sampled certification is never complete().
        std::size_t edgeStride{1};
        /// Failed facets (free or uncertified) after which certification stops (0: examine all):
        /// it examines every edge up to the one that owns the maxFailures-th failure in edge
        /// order and none beyond, so the counts and examples are those of one worker walking
        /// the edges in order and stopping there, whatever the threads and the device
        /// (proof/failure_bound.h). onFacet may also hear of facets beyond that edge.
        std::size_t maxFailures{0};
        /// Also bound the spheres' motion from each witness by their speeds there
        /// (scene/sphere_local_speed.h), taking the smaller of that and the
        /// configuration-independent bound: fewer bisections where the chain is folded.
        bool localBounds{true};
        /// Also try each penetrating pair to first order: move its spheres by their Jacobians at
        /// the witness to every vertex of the piece (the signed distance is convex, so the
        /// vertices bound the piece), plus a second-order rest (scene/sphere_jacobian.h).
        bool firstOrder{true};
        /// When no single pair covers a piece, try the penetrating and nearby pairs together, to
        /// first order: a weighted mean of their penetration bounds positive at every vertex
        /// (proof/matrix_game.h finds the weights). Needs firstOrder. Covers the seams where one
        /// pair's penetration ends as another's begins, which no single pair can.
        bool multiPair{true};
        /// Try a piece's vertices as witnesses before bisecting it, as certification did before
        /// multiPair (kept for benchmarks/certify_bench's side-by-side runs). Off: only where the
        /// piece may not be bisected, which is as sound and, on 6-DoF proofs, several times faster.
        bool vertexWitnessesFirst{false};
        /// Witness margin (world units) kept beyond the Lipschitz bound, for rounding.
        double slack{1e-9};
        /// Worker threads (0 = all).
        unsigned threads{0};
        /// Configurations kept as examples of free facet points and of uncertified pieces.
        std::size_t examples{3};
        /// Makes the batch examiner of one certification's tables (the CUDA backend:
        /// cuda::deviceFacetExaminer). The facets of the device's runs of edges (below) are then
        /// gathered in batches of batchFacets and examined there first; the CPU walks only those
        /// it does not certify. The result is the CPU's alone would be: the examination is the
        /// same code and arithmetic. Null, or an examiner that cannot be made: every facet on the
        /// CPU. One that throws is not called again in that certification, and its batch is
        /// walked on the CPU.
        std::function<FacetBatchExaminer(const CertificationTables &)> batchExaminer;
        std::size_t batchFacets{std::size_t{1} << 16};
        /// Makes the edge examiner of one certification (cuda::deviceEdgeExaminer): the traced
        /// edges of the device's runs are then examined there, each with all the facets it
        /// owns, enumeration included, and the CPU itself walks the facets of the edges it does
        /// not certify (batchExaminer is then not made: it serves only where no edge examiner
        /// is made). The same result again. Not used when onFacet is set (it needs every facet's
        /// simplex on the CPU). Unmade: batchExaminer's batches instead; throwing: the rest on
        /// the CPU.
        ///
        /// The device is one worker among the CPU's (proof/edge_runs.h): a worker that finds it
        /// free gives it the next run of edges, at most batchEdges, sized to its measured speed
        /// against the CPU workers'; a worker that finds it busy walks a short run itself. So a
        /// device slower than the CPU costs about one worker's share, not the certification's
        /// pace, and the verdict, counts and examples never depend on how the edges were shared.
        std::function<EdgeBatchExaminer(const CertificationTables &, const SurfaceTables &)> edgeExaminer;
        std::size_t batchEdges{std::size_t{1} << 16};
        /// Polled by one worker every 256 of its edges; true ends the certification incomplete.
        std::function<bool()> shouldStop;
        /// Called with each facet's fine simplex (N + 1 vertices of N unit coordinates each,
        /// row-major, and M's N + 1 values there), N, and whether it was certified: for
        /// independent checks of the verdicts (benchmarks/surface_sample --certified). Called from
        /// the worker threads, concurrently unless threads is 1; a facet certified when retried
        /// (retryFacets) is reported again, certified, after the first pass.
        std::function<void(const double *vertices, const double *values, int dimension, bool certified)> onFacet;
    };

    /// \brief The outcome of certifying a proof's facets.
    struct FacetCertification
    {
        /// Fine N-simplices the surface passes through (each facet is the surface inside one).
        std::size_t facets{0};
        /// Facets every piece of which has a witness.
        std::size_t certified{0};
        /// Facets with a collision-free configuration found on them: the proof is not sound
        /// there, whatever its vertices say.
        std::size_t freeFacets{0};
        /// Facets with a piece left without a witness after maxDepth bisections.
        std::size_t uncertified{0};
        /// Of the certified facets, those a device examiner certified (CertificationOptions::
        /// edgeExaminer, batchExaminer); the CPU walked the rest. How the work was shared, not a
        /// verdict: it depends on the device's speed against the CPU's.
        std::size_t facetsOnDevice{0};
        /// Pieces examined, pieces certified by the joint limits, the deepest bisection used.
        std::size_t pieces{0}, piecesOutsideLimits{0};
        int deepest{0};
        /// Free configurations found on facets, and centroids of uncertified pieces.
        std::vector<Eigen::VectorXd> freeExamples, uncertifiedExamples;

        /// Stopped before every facet was examined: by CertificationOptions::shouldStop, or
        /// after maxFailures failed facets.
        bool stopped{false};
        /// Only a sample of the facets was examined (CertificationOptions::edgeStride > 1).
        bool sampled{false};

        bool complete() const
        {
            return !stopped && !sampled && facets > 0 && certified == facets;
        }
    };

    /// \brief Certifies every facet of \e proof's surface: the zero set of M's linear
    /// interpolant inside each fine N-simplex that has a traced edge. A piece of a facet (the
    /// surface inside a bisection of the simplex: the same interpolant, so the same surface) is
    /// certified by the joint limits when all its vertices are beyond one limit, or by a witness:
    /// a robot sphere and an obstacle (or two spheres of a self-collision pair) whose penetration
    /// at one point of the piece exceeds how far the sphere centres can move to any other point
    /// of it (scene/sphere_speed.h), or stays positive over it to first order
    /// (scene/sphere_jacobian.h), or several such pairs at once (proof/matrix_game.h;
    /// docs/soundness.md, steps 4-7). Pieces without one are bisected at their longest edge.
    /// Assumes the proof passed verifyProof at level vertices (its edges cross, closed).
    FacetCertification certifyFacets(const InfeasibilityProof &proof, const CertificationModel &model,
                                     const CertificationOptions &options = {});

    /// \brief The tables certifyFacets examines \e proof's facets with (options.slack widened by
    /// the model's sphereSlack). Throws std::invalid_argument when the model's joint limits and
    /// the proof differ in dimension.
    CertificationTables certificationTables(const InfeasibilityProof &proof, const CertificationModel &model,
                                            const CertificationOptions &options);

    /// \brief The batch examination a device runs (proof::precheckFacet per facet), run on the
    /// CPU's threads here: the reference the CUDA kernel is tested against, and a check that
    /// examined batches give certifyFacets' own result.
    FacetBatchExaminer hostFacetExaminer(const CertificationTables &tables, unsigned threads = 1);

    /// \brief The edge examination a device runs (proof::precheckEdge per edge), on the CPU's
    /// threads: the CUDA kernel's reference, and a check of certifyFacets' edge batches.
    EdgeBatchExaminer hostEdgeExaminer(const CertificationTables &tables, const SurfaceTables &surface,
                                       unsigned threads = 1);

    /// \brief The surface tables of \e proof with \e function (its function(); keep both alive).
    SurfaceTables surfaceTables(const InfeasibilityProof &proof, const manifold::RbfFunction &function);

    /// \brief One line that says what certifyFacets found.
    std::string describe(const FacetCertification &certification);

    /// \brief Whether certification \e a left less to mend than \e b: one that examined every
    /// facet before one that stopped; of two that examined every facet, the fewer failed facets;
    /// of two that stopped (at the same number of failures, as a level search's do), the smaller
    /// share of the facets examined.
    bool fewerFailures(const FacetCertification &a, const FacetCertification &b);
}  // namespace ompl_infeas::proof

#endif
