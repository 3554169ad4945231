#ifndef OMPL_INFEAS_PLANNER_INFEASIBILITY_PRM_H
#define OMPL_INFEAS_PLANNER_INFEASIBILITY_PRM_H

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_infeas/cuda/device_list.h"
#include "ompl_infeas/learning/inner_side.h"
#include "ompl_infeas/planner/milestone_placement.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/infeasibility_proof.h"

namespace ompl_infeas
{
    namespace detail
    {
        class RoadmapPRM;
        class RecordingValidityChecker;
        class CollisionMemory;
    }  // namespace detail
    namespace scene
    {
        class SceneChecker;
    }  // namespace scene
    namespace cuda
    {
        class DeviceCollisionChecker;
    }  // namespace cuda

    /// \brief What one solve cycle did (for progress output); times are totals so far, seconds.
    struct CycleReport
    {
        int cycle{0};
        std::size_t milestones{0}, invalidSamples{0}, supportVectors{0}, tracedEdges{0}, freePoints{0};
        /// \brief The inner class of the last training: "start" or "goal" (the roadmap component
        /// inner_class chose; empty before the first training), and its milestones (before
        /// thinning).
        std::string innerSide;
        std::size_t innerMilestones{0};
        /// \brief Where this cycle's free manifold points joined the roadmap (all zero without any).
        MilestonePlacement freePlacement;
        /// \brief The kernel width gamma of the last training (unit-cube coordinates).
        double gamma{0};
        /// \brief The fine triangulation's scale lambda of the last trace (unit-cube coordinates).
        double lambda{0};
        double roadmap{0}, learn{0}, seeds{0}, triangulate{0}, check{0};
        /// \brief How the cycle ended: "no classes yet", "start and goal on one side", "no seeds",
        /// "trace cut short", "free points returned", "not separated", "proof", ...
        std::string outcome;
    };

    /// \brief A PRM that either finds a path or proves that none exists.
    ///
    /// Each solve cycle grows OMPL's PRM for a slice of time (a path ends the solve), learns an
    /// RBF-SVM manifold separating the free samples of the start's or the goal's roadmap
    /// component (inner_class chooses which) from every other sample (colliding ones included),
    /// samples seeds on it, traces it by batch triangulation on a Coxeter triangulation of the
    /// joint-limit cube, and checks every intersection point. Free points go back into the
    /// roadmap; when none is
    /// free, the traced surface is closed and it separates start from goal (odd crossing
    /// count), the planner verifies the proof independently and returns
    /// PlannerStatus::INFEASIBLE, with the proof in getProof().
    ///
    /// Works on any RealVectorStateSpace with bounds and any thread-safe StateValidityChecker;
    /// a goal must be a single state (GoalState) for a proof. Parameters (settable by name):
    /// lambda, subdivision, svm_gamma, svm_c, seeds_per_cycle, roadmap_slice, backend,
    /// memory_cap_mb, refine_tolerance, threads, and the rest declared in the constructor
    /// (docs/planner.md lists them all).
    class InfeasibilityPRM : public ompl::base::Planner
    {
    public:
        explicit InfeasibilityPRM(const ompl::base::SpaceInformationPtr &si);
        ~InfeasibilityPRM() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /// \brief Called on the solve thread after every cycle.
        void setCycleCallback(std::function<void(const CycleReport &)> callback);

        /// \brief The proof of the last INFEASIBLE answer, or nullptr.
        std::shared_ptr<const proof::InfeasibilityProof> getProof() const;

        /// \brief With proof_level=certified: of the proofs valid at level vertices that
        /// certification refused since the last clear(), the one that left the least to mend
        /// (proof::fewerFailures), or nullptr. `ompl_infeas certify` can try more levels, patches
        /// or a finer lattice on it (docs/planner.md, "Finer lattices").
        std::shared_ptr<const proof::InfeasibilityProof> getRefusedProof() const;

        /// \brief Fine simplex size, in the unit cube of the joint limits; 0 picks it per cycle
        /// from the gap between the classes and the kernel width (docs/planner.md).
        void setLambda(double lambda);
        double getLambda() const;
        /// \brief Batch triangulation's subdivision factor k (coarse trace at lambda * k).
        void setSubdivision(int k);
        int getSubdivision() const;
        /// \brief RBF kernel width (0: automatic) and soft-margin penalty of the SVM.
        void setSvmGamma(double gamma);
        double getSvmGamma() const;
        void setSvmC(double c);
        double getSvmC() const;
        /// \brief How the automatic kernel width (svm_gamma = 0) is chosen: "scale" (the default,
        /// 1 / (n var) of the training rows, raised while start and goal fall on one side) or
        /// "gap" (the kernel's half-value width is half the 25% quantile of the distances from
        /// the inner free samples to the nearest outer free sample, raised the same way).
        void setSvmGammaRule(const std::string &rule);
        std::string getSvmGammaRule() const;
        /// \brief Start each cycle's SVM training from the previous cycle's multipliers for the
        /// support vectors that are training rows again (default on; the solution meets the same
        /// optimality conditions either way).
        void setSvmWarmStart(bool warm);
        bool getSvmWarmStart() const;
        /// \brief Seed optimisations per cycle.
        void setSeedsPerCycle(int seeds);
        int getSeedsPerCycle() const;
        /// \brief Seconds of roadmap growth per cycle.
        void setRoadmapSlice(double seconds);
        double getRoadmapSlice() const;
        /// \brief "auto", "cpu" or "cuda". For problems built from a scene (scene::makeSimpleSetup),
        /// intersection points are checked in batches by the scene's checker: on the GPU with
        /// "cuda" (an error at setup without a usable device) or "auto" (when one is usable),
        /// else on all CPU threads. The values of M at batch triangulation's fine vertices come
        /// from the GPU with "cuda" or "auto" too (for any problem); the rest of tracing runs on
        /// the CPU.
        void setBackend(const std::string &backend);
        std::string getBackend() const;
        /// \brief The CUDA devices of the GPU backend: "all" (the default: every usable device)
        /// or a comma-separated list of indices such as "0,1". Batch triangulation's fine stage
        /// (and the fused check) is spread over them, each device taking a contiguous share of
        /// every batch, with one device's result; the traces and other device work run on the
        /// first. An index may repeat ("0,0": two shares on one GPU). Refused at once when it
        /// does not parse, at setup when it names a device that does not exist.
        void setDevices(const std::string &devices);
        std::string getDevices() const;
        /// \brief The class of the colliding samples (sampled and traced): "outer" (the default
        /// and the paper's choice) or "nearest" (the class of the nearest free sample, which puts
        /// the surface mid-way through the obstacle band; learning/medial_labels.h). Why outer is
        /// the default: docs/planner.md. Setting it affects the next cycle.
        void setCollidingLabels(const std::string &labels);
        std::string getCollidingLabels() const;
        /// \brief Which of the start's and the goal's roadmap components trains as the inner
        /// class (label +1), each cycle: "fewer" (the one with fewer milestones, the default),
        /// "spread" (the one whose milestones spread less in the unit cube), "start" or "goal".
        /// Why fewer is the default: docs/planner.md. Setting it affects the next cycle.
        void setInnerClass(const std::string &rule);
        std::string getInnerClass() const;
        /// \brief The intersecting edges one trace may have: pilot traces at coarser scales predict
        /// the count at lambda (set or automatic), and lambda is coarsened to stay within it
        /// (0: trace at lambda whatever the count; default 2,000,000, a few seconds of a cycle
        /// on two cores).
        void setEdgeBudget(double edges);
        double getEdgeBudget() const;
        /// \brief Memory cap for batch triangulation, MiB (0: no cap).
        void setMemoryCap(double megabytes);
        double getMemoryCap() const;
        /// \brief Refine intersection points along their edges to |M| <= tolerance (0: off).
        void setRefineTolerance(double tolerance);
        double getRefineTolerance() const;
        /// \brief Configurations drawn per cycle near the one of the start's and the goal's
        /// components with fewer milestones (whichever inner_class trains as inner), checked,
        /// and added to the roadmap when free (0: off).
        void setInnerSamples(int count);
        int getInnerSamples() const;
        /// \brief Configurations drawn around each free point a trace finds (at most 2,000 a
        /// cycle), checked, and added to the roadmap (free) or to the colliding samples, so that
        /// the next manifold learns the obstacle's shape where the last one crossed free space
        /// (0: off).
        void setFreePointSamples(int count);
        int getFreePointSamples() const;

        /// \brief The level a proof must reach before solve returns INFEASIBLE: "vertices"
        /// (default: every intersection point invalid, the paper's level) or "certified" (every
        /// point of the surface invalid under the scene's sphere model, proof/facet_certification.h;
        /// only a scene's problem can reach it). Free points found on facets go back to the
        /// roadmap as the trace's free points do.
        void setProofLevel(const std::string &level);
        const std::string &getProofLevel() const;
        /// \brief proof_level certified: how many times one training's surface may be traced again
        /// at a shifted level M = -s when certification refuses its proof for failures all on one
        /// side of M = 0 (planner/level_search.h; 0: never, the free points found go to the
        /// roadmap and the next cycle trains again, as before).
        void setLevelRetraces(int retraces);
        int getLevelRetraces() const;
        /// \brief proof_level certified: after the shifted levels, how many rounds of local
        /// patches one training's surface may get (proof/level_patches.h): narrow bumps at the
        /// failures of a refused level, which move the surface there only, each round traced and
        /// certified again while it leaves fewer failures (one that leaves no fewer is tried again
        /// with half its change, up to three times while each half leaves fewer than the try
        /// before), a round that met free space at a few
        /// vertices stepping back there by half its change; from each refused level in turn, the
        /// one that left the least to mend first (0: none); then as many pull-back rounds from
        /// each shifted level whose trace met free space at a few vertices (proof/patch_rounds.h).
        /// See docs/planner.md, "Local patches", "Step backs" and "Pull-back rounds".
        void setPatchRounds(int rounds);
        int getPatchRounds() const;
        /// \brief proof_level certified: a complete certification with at most this many facets
        /// without a witness (free facets or not) examines them again in up to 65,536 pieces each,
        /// not 4,096 (default 64, as certify's --retry-facets; 0: never; at most 1,000,
        /// proof::kMostRetryFacets, which verify always retries). The verdicts are as sound
        /// either way; more retries cost time only where that few are left.
        void setRetryFacets(int facets);
        int getRetryFacets() const;
        /// \brief The half-value width of a patch, in fine simplices (lambda): > 0.
        void setPatchWidth(double width);
        double getPatchWidth() const;
        /// \brief How far each patch moves the surface: "value" (default: step times the traced
        /// function's value at the failure, which mends chords) or "probe" (to the middle of the
        /// band of collision the validity checker finds along the gradient there, for failures
        /// in the function's own zero set; proof/patch_probe.h).
        void setPatchTarget(const std::string &target);
        const std::string &getPatchTarget() const;
        /// \brief Each patch's bump: "gaussian" (default) or "wendland" (zero beyond about four
        /// and a half widths, so a patch leaves the rest of the surface exactly where it was;
        /// manifold/function_views.h).
        void setPatchShape(const std::string &shape);
        const std::string &getPatchShape() const;
        /// \brief Which colliding manifold points the next trainings keep (outer rows): "first"
        /// (default: the first 20,000, sampled configurations' included, and no later ones) or
        /// "recent" (a uniform sample of 5,000 of each trace's, the last four traces' worth, and
        /// the sampled ones beside them). Setting it drops the points kept so far. See
        /// docs/planner.md, "The training rows".
        void setKeptCollisions(const std::string &policy);
        const std::string &getKeptCollisions() const;
        /// \brief How the inner class is thinned to svm_inner_rows for training: "even" (every
        /// k-th row, the default) or "boundary" (its rows nearest the outer class first, 30% of
        /// the rows spread over the rest; see docs/planner.md, "The training rows").
        void setInnerThinning(const std::string &rule);
        const std::string &getInnerThinning() const;
        /// \brief The most rows of each class one training uses (defaults 3,000 inner and 8,000
        /// outer; the training's cost grows with the square of the rows).
        void setSvmInnerRows(int rows);
        int getSvmInnerRows() const;
        void setSvmOuterRows(int rows);
        int getSvmOuterRows() const;
        /// \brief Worker threads for tracing and checking (0: all).
        void setThreads(int threads);
        int getThreads() const;

        /// \brief The last CUDA error a solve met since clear() (empty when none). With backend
        /// "auto" that solve went on on the CPU; with "cuda" it returned PlannerStatus::ABORT.
        /// Either way the GPU objects are made again at the next solve.
        const std::string &getLastDeviceError() const;
        /// \brief The stage the planner is in: "idle", "roadmap", "learn", "seeds",
        /// "triangulate", "check", "verify" or "certify". Safe to read from any thread (a
        /// termination condition, a progress display); also the progress property "stage".
        const char *getStage() const;

    private:
        struct Cycle;
        // The GPU objects of backend cuda or auto (a device checker for a scene's problem, and
        // device tracing), made at setup and again at a solve after a CUDA error dropped them.
        void attachDevice();
        // shareDevices_ from backend_ and devices_; std::invalid_argument for a missing device.
        void resolveShareDevices();
        // The collision checker held on \e device, or null.
        cuda::DeviceCollisionChecker *checkerOn(int device) const;
        // A CUDA error while solving: logged and kept for getLastDeviceError(). With backend
        // "cuda" it is rethrown, and solve returns ABORT; otherwise the caller goes on on the CPU.
        void deviceFailed(const std::exception &error, const char *what);
        bool runCycle(const ompl::base::PlannerTerminationCondition &ptc, Cycle &cycle);
        void report() const;
        bool validConfiguration(const double *q) const;
        // Free configurations become PRM milestones (polling ptc), colliding ones the colliding
        // samples of the next trainings (up to the cap; moved from).
        // Returns where the new milestones are in the roadmap once all are added.
        MilestonePlacement addMilestones(const std::vector<std::vector<double>> &free,
                                         const ompl::base::PlannerTerminationCondition &ptc);
        void keepCollisions(const std::vector<std::vector<double>> &colliding);
        // The seed of a trace's reservoir (kept_collisions).
        std::uint64_t traceSeed();
        // proof_level certified: certifies the proof's facets (level set on success); the free
        // points found on them go to the roadmap, and so do free configurations found next to
        // the pieces without a witness (planner/free_near.h); those without one go to the
        // colliding samples.
        // Records the failures and the traced function's values there in \e level (for
        // LevelSearch and the patches).
        struct LevelTrace;
        bool certify(proof::InfeasibilityProof &proof, const Cycle &cycle, LevelTrace &level,
                     const ompl::base::PlannerTerminationCondition &ptc);
        // How one level's trace ended: a proof (certified when proof_level asks), free points at
        // its vertices, a proof certification refused, or anything else (no retrace).
        enum class LevelOutcome
        {
            Proof,
            FreePoints,
            Refused,
            Other
        };
        // Seeds, traces and checks the zero set of \e surface (the training's function, its
        // level shifted by level.shift, and patched in round level.patchRound), and builds and
        // verifies its proof.
        LevelOutcome traceLevel(const ompl::base::PlannerTerminationCondition &ptc, Cycle &cycle,
                                const manifold::RbfFunction &surface, LevelTrace &level);
        // Checks configurations; the free ones become milestones, the others colliding samples.
        void addSamples(const std::vector<std::vector<double>> &configurations, const Cycle &cycle,
                        const ompl::base::PlannerTerminationCondition &ptc);
        // valid[k] = 1 when configuration k (unit-cube point k, mapped) is valid, bounds included.
        std::vector<std::uint8_t> checkPoints(const double *unitPoints, const double *configurations,
                                              std::size_t count, unsigned workers);

        double lambda_{0.01};  // 0: automatic, from the gap between the classes
        int subdivision_{4};
        double svmGamma_{0.0};
        std::string svmGammaRule_{"scale"};
        double svmC_{1e4};
        int seedsPerCycle_{40};
        double roadmapSlice_{0.25};
        std::string backend_{"auto"};
        cuda::DeviceList devices_;
        std::vector<int> shareDevices_;  // devices_ resolved at setup: the device of each share
        std::string collidingLabels_{"outer"};
        learning::InnerClassRule innerClass_{learning::InnerClassRule::Fewer};
        double memoryCapMb_{0.0};
        double edgeBudget_{2e6};
        double refineTolerance_{0.0};
        int innerSamples_{0};
        int freePointSamples_{0};
        int levelRetraces_{3};
        int patchRounds_{0};
        int retryFacets_{static_cast<int>(proof::CertificationOptions{}.retryFacets)};
        double patchWidth_{3.0};
        std::string patchTarget_{"value"};
        std::string patchShape_{"gaussian"};
        std::string proofLevel_{"vertices"};
        bool svmWarmStart_{true};
        int threads_{0};
        std::string innerThinning_{"even"};
        std::string keptCollisions_{"first"};
        int svmInnerRows_{3000};
        int svmOuterRows_{8000};
        ompl::RNG rng_;

        std::shared_ptr<detail::RecordingValidityChecker> recorder_;
        ompl::base::SpaceInformationPtr recordingSi_;
        std::shared_ptr<detail::RoadmapPRM> prm_;
        // The colliding points of the last traces, and the colliding sampled configurations.
        std::unique_ptr<detail::CollisionMemory> traceCollisions_, sampledCollisions_;
        std::optional<manifold::RbfFunction> previousManifold_;  // the last trained, for warm starts
        std::shared_ptr<const proof::InfeasibilityProof> proof_;
        // The refusal that left the least to mend, and what certification said of it.
        std::shared_ptr<const proof::InfeasibilityProof> refusedProof_;
        proof::FacetCertification refusal_;
        std::function<void(const CycleReport &)> cycleCallback_;
        std::string outcome_;
        std::shared_ptr<const scene::SceneChecker> sceneChecker_;
        std::unique_ptr<cuda::DeviceCollisionChecker> deviceChecker_;  // on shareDevices_[0]
        // The fused check's checkers on the other devices of shareDevices_, one per device.
        std::vector<std::unique_ptr<cuda::DeviceCollisionChecker>> shareCheckers_;
        /// Values at fine vertices on the GPU (backend cuda or auto with a device; off after a
        /// CUDA error).
        bool useDeviceTracing_{false};
        bool deviceCheckerFailed_{false};  // a CUDA error in its checks: the CPU checks until the next solve
        std::string lastDeviceError_;
        std::atomic<const char *> stage_{"idle"};
        Eigen::VectorXd offsetFraction_;  // the lattice offset in units of the coarse simplex
        // Automatic kernel width grows while the SVM puts start and goal on one side: a small
        // inner class (a goal pocket with one sample) needs a narrow kernel to be enclosed.
        double gammaBoost_{1.0};

        // Statistics of the last solve, for planner data and benchmarks.
        std::atomic<int> cycles_{0};  // read by the "cycles" progress property while solving
        std::size_t supportVectors_{0}, tracedEdges_{0}, freePoints_{0}, innerMilestones_{0};
        MilestonePlacement freePlacement_;
        double lastGamma_{0};
        double lastLambda_{0};
        std::string innerSide_;
        double timeRoadmap_{0}, timeLearn_{0}, timeSeeds_{0}, timeTriangulate_{0}, timeCheck_{0}, timeToProof_{0};
    };
}  // namespace ompl_infeas

#endif
