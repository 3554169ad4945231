#include "ompl_infeas/planner/infeasibility_prm.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_infeas/core/parallel_for.h"
#include "ompl_infeas/cuda/collision_checker.h"
#include "ompl_infeas/cuda/facet_certifier.h"
#include "ompl_infeas/cuda/cuda_error.h"
#include "ompl_infeas/cuda/devices.h"
#include "ompl_infeas/cuda/rbf_evaluator.h"
#include "ompl_infeas/cuda/subdivider.h"
#include "ompl_infeas/cuda/tracer.h"
#include "ompl_infeas/cuda/subdivision_geometry.h"
#include "ompl_infeas/learning/manifold_learner.h"
#include "ompl_infeas/learning/medial_labels.h"
#include "ompl_infeas/learning/inner_side.h"
#include "ompl_infeas/learning/pocket_samples.h"
#include "ompl_infeas/learning/seed_sampler.h"
#include "ompl_infeas/learning/training_set.h"
#include "ompl_infeas/planner/collision_memory.h"
#include "ompl_infeas/planner/device_subdivision.h"
#include "ompl_infeas/planner/free_near.h"
#include "ompl_infeas/planner/level_search.h"
#include "ompl_infeas/planner/parameter_checks.h"
#include "ompl_infeas/planner/roadmap_access.h"
#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/level_patches.h"
#include "ompl_infeas/proof/patch_probe.h"
#include "ompl_infeas/proof/patch_rounds.h"
#include "ompl_infeas/proof/level_retrace.h"
#include "ompl_infeas/scene/ompl_setup.h"
#include "ompl_infeas/tracing/batch_triangulation.h"
#include "ompl_infeas/tracing/edge_budget.h"
#include "ompl_infeas/tracing/separation.h"

namespace ompl_infeas
{
    namespace ob = ompl::base;
    using Clock = std::chrono::steady_clock;

    namespace
    {
        double since(Clock::time_point t)
        {
            return std::chrono::duration<double>(Clock::now() - t).count();
        }

        // valid[k]: point k (unit cube) does not collide and lies in the cube, the planner's
        // bounds (checkPoints' rule, with the device's collision verdicts).
        std::vector<std::uint8_t> insideUnitBox(const double *points, const std::uint8_t *collides, std::size_t count,
                                                int n)
        {
            std::vector<std::uint8_t> valid(count, 0);
            for (std::size_t k = 0; k < count; ++k)
            {
                bool inside = collides[k] == 0;
                for (int i = 0; i < n && inside; ++i)
                    inside = points[k * n + i] >= 0.0 && points[k * n + i] <= 1.0;
                valid[k] = inside ? 1 : 0;
            }
            return valid;
        }

        // The rows of evenlySpaced: seeds start from all over a class.
        Eigen::MatrixXd everyStride(const Eigen::MatrixXd &rows, std::size_t cap)
        {
            const std::vector<std::size_t> picked = learning::evenlySpaced(static_cast<std::size_t>(rows.rows()), cap);
            Eigen::MatrixXd out(static_cast<Eigen::Index>(picked.size()), rows.cols());
            for (std::size_t r = 0; r < picked.size(); ++r)
                out.row(static_cast<Eigen::Index>(r)) = rows.row(static_cast<Eigen::Index>(picked[r]));
            return out;
        }

        std::string formatLevel(double level)
        {
            char text[32];
            std::snprintf(text, sizeof text, "%.3g", level);
            return text;
        }

        constexpr double maxGammaBoost = 4096.0;
        constexpr std::size_t maxFreeMilestones = 2000, maxManifoldCollisions = 20000;
        // kept_collisions = recent: of each trace's colliding points a uniform sample of this
        // many is kept, so that the kept points are those of the last few surfaces
        // (collision_memory.h); the sampled ones are kept whole, up to the cap.
        constexpr std::size_t collisionsPerTrace = 5000;
        constexpr double minAutoLambda = 0.002, maxAutoLambda = 0.05;
        // The coarsest pilot trace of the edge budget (tracing/edge_budget.h).
        constexpr double pilotLambda = 0.2;
        // A trace is cut short after this many budgets of edges.
        constexpr double traceCapBudgets = 4.0;
        // Failures a certification stops at when the level may still be shifted: on the 6-DoF
        // key they were spread evenly over the surface, so 256 are a fair sample of their side
        // at a tenth of a full refusal's cost (planner/level_search.h).
        constexpr std::size_t levelProbeFailures = 256;
        // free_point_samples: at most this many a cycle (the early cycles find 2,000 free points,
        // and each free sample is a PRM milestone to connect), at these unit-cube radii (from
        // a fifth of the default lattice step to a few steps).
        constexpr std::size_t maxFreePointSamples = 2000;
        constexpr double freePointMinRadius = 0.002, freePointMaxRadius = 0.03;
        // svm_gamma_rule = gap: the quantile of the inner-to-outer free gaps, and the clamp of
        // the kernel's half-value width (unit cube) it gives.
        constexpr double gapQuantile = 0.25, minGapKernelWidth = 0.002, maxGapKernelWidth = 0.5;
    }  // namespace

    struct InfeasibilityPRM::Cycle
    {
        Clock::time_point solveStart;
        Eigen::VectorXd lower, width, start, goal;  // configuration coordinates
        Eigen::VectorXd startUnit, goalUnit;        // start and goal in the unit cube (empty without a goal state)
    };

    struct InfeasibilityPRM::LevelTrace
    {
        Eigen::MatrixXd seedStarts;  // unit-cube rows the seeds are sampled from
        double lambda{0.0};          // the scale; the first level's edge budget may change it
        bool chooseLambda{true};
        bool innerIsStart{true};
        double shift{0.0};           // the traced level is M = -shift
        bool retracesLeft{false};    // another level may follow this one's refusal
        int patchRound{0};           // 0: no patches; else the round of proof/level_patches.h
        bool pullingBack{false};     // the patches take a shifted level back toward M = 0 (patch_rounds.h)
        // A shifted level's or a patch round's free vertices, when its whole trace met free space
        // at a few (proof::mostPulledBackVertices): where a pull-back round goes, or a step back.
        std::optional<proof::PatchSites> freeVertices;
        proof::PatchSites failures;  // certification's failures, and the traced function there
        proof::FacetCertification certification;  // of the last refusal
    };

    InfeasibilityPRM::InfeasibilityPRM(const ob::SpaceInformationPtr &si)
      : ob::Planner(si, "InfeasibilityPRM")
      , traceCollisions_(std::make_unique<detail::CollisionMemory>(maxManifoldCollisions, collisionsPerTrace))
      , sampledCollisions_(std::make_unique<detail::CollisionMemory>(maxManifoldCollisions, maxManifoldCollisions))
    {
        specs_.approximateSolutions = false;
        specs_.multithreaded = true;
        specs_.provingSolutionNonExistence = true;
        declareParam<double>("lambda", this, &InfeasibilityPRM::setLambda, &InfeasibilityPRM::getLambda,
                             "0.:0.001:0.5");
        declareParam<int>("subdivision", this, &InfeasibilityPRM::setSubdivision, &InfeasibilityPRM::getSubdivision,
                          "1:1:32");
        declareParam<double>("svm_gamma", this, &InfeasibilityPRM::setSvmGamma, &InfeasibilityPRM::getSvmGamma,
                             "0.:1.:10000.");
        declareParam<std::string>("svm_gamma_rule", this, &InfeasibilityPRM::setSvmGammaRule,
                                  &InfeasibilityPRM::getSvmGammaRule);
        declareParam<double>("svm_c", this, &InfeasibilityPRM::setSvmC, &InfeasibilityPRM::getSvmC, "0.01:1.:1e9");
        declareParam<int>("seeds_per_cycle", this, &InfeasibilityPRM::setSeedsPerCycle,
                          &InfeasibilityPRM::getSeedsPerCycle, "1:1:10000");
        declareParam<double>("roadmap_slice", this, &InfeasibilityPRM::setRoadmapSlice,
                             &InfeasibilityPRM::getRoadmapSlice, "0.01:0.05:60.");
        declareParam<std::string>("backend", this, &InfeasibilityPRM::setBackend, &InfeasibilityPRM::getBackend);
        declareParam<std::string>("devices", this, &InfeasibilityPRM::setDevices, &InfeasibilityPRM::getDevices);
        declareParam<std::string>("colliding_labels", this, &InfeasibilityPRM::setCollidingLabels,
                                  &InfeasibilityPRM::getCollidingLabels);
        declareParam<double>("memory_cap_mb", this, &InfeasibilityPRM::setMemoryCap, &InfeasibilityPRM::getMemoryCap,
                             "0.:64.:1000000.");
        declareParam<double>("refine_tolerance", this, &InfeasibilityPRM::setRefineTolerance,
                             &InfeasibilityPRM::getRefineTolerance, "0.:1e-9:1.");
        declareParam<std::string>("inner_class", this, &InfeasibilityPRM::setInnerClass,
                                  &InfeasibilityPRM::getInnerClass);
        declareParam<int>("inner_samples", this, &InfeasibilityPRM::setInnerSamples,
                          &InfeasibilityPRM::getInnerSamples, "0:100:100000");
        declareParam<int>("free_point_samples", this, &InfeasibilityPRM::setFreePointSamples,
                          &InfeasibilityPRM::getFreePointSamples, "0:1:1000");
        declareParam<std::string>("proof_level", this, &InfeasibilityPRM::setProofLevel,
                                  &InfeasibilityPRM::getProofLevel);
        declareParam<int>("level_retraces", this, &InfeasibilityPRM::setLevelRetraces,
                          &InfeasibilityPRM::getLevelRetraces, "0:1:16");
        declareParam<int>("patch_rounds", this, &InfeasibilityPRM::setPatchRounds, &InfeasibilityPRM::getPatchRounds,
                          "0:1:64");
        declareParam<int>("retry_facets", this, &InfeasibilityPRM::setRetryFacets,
                          &InfeasibilityPRM::getRetryFacets, "0:64:1000");
        declareParam<double>("patch_width", this, &InfeasibilityPRM::setPatchWidth, &InfeasibilityPRM::getPatchWidth,
                             "0.5:0.5:100.");
        declareParam<std::string>("patch_target", this, &InfeasibilityPRM::setPatchTarget,
                                  &InfeasibilityPRM::getPatchTarget, "value,probe");
        declareParam<std::string>("patch_shape", this, &InfeasibilityPRM::setPatchShape,
                                  &InfeasibilityPRM::getPatchShape, "gaussian,wendland");
        declareParam<bool>("svm_warm_start", this, &InfeasibilityPRM::setSvmWarmStart,
                           &InfeasibilityPRM::getSvmWarmStart, "0,1");
        declareParam<double>("edge_budget", this, &InfeasibilityPRM::setEdgeBudget, &InfeasibilityPRM::getEdgeBudget,
                             "0.:100000.:1e9");
        declareParam<int>("threads", this, &InfeasibilityPRM::setThreads, &InfeasibilityPRM::getThreads, "0:1:1024");
        declareParam<std::string>("kept_collisions", this, &InfeasibilityPRM::setKeptCollisions,
                                  &InfeasibilityPRM::getKeptCollisions);
        declareParam<std::string>("inner_thinning", this, &InfeasibilityPRM::setInnerThinning,
                                  &InfeasibilityPRM::getInnerThinning);
        declareParam<int>("svm_inner_rows", this, &InfeasibilityPRM::setSvmInnerRows,
                          &InfeasibilityPRM::getSvmInnerRows, "1:500:1000000");
        declareParam<int>("svm_outer_rows", this, &InfeasibilityPRM::setSvmOuterRows,
                          &InfeasibilityPRM::getSvmOuterRows, "1:500:1000000");
        // OMPL's benchmark samples progress properties from another thread while solve runs.
        addPlannerProgressProperty("stage STRING", [this] { return std::string(getStage()); });
        addPlannerProgressProperty("cycles INTEGER", [this] { return std::to_string(cycles_.load()); });
    }

    InfeasibilityPRM::~InfeasibilityPRM() = default;

    void InfeasibilityPRM::setup()
    {
        ob::Planner::setup();
        const auto *space = dynamic_cast<const ob::RealVectorStateSpace *>(si_->getStateSpace().get());
        if (space == nullptr)
            throw ompl::Exception(getName(), "needs a RealVectorStateSpace (the joint-limit box); got " +
                                                 si_->getStateSpace()->getName());
        space->getBounds().check();
        if (backend_ == "cuda" && !cuda::available())
            throw ompl::Exception(getName(), "backend 'cuda': no usable CUDA device (" +
                                                 cuda::queryDevices().whyNone + "); use 'cpu' or 'auto'");
        // A scene's own checker checks many points at once (and on the GPU); any other checker
        // is called point by point on all threads.
        const auto *sceneValidity =
            dynamic_cast<const scene::SceneValidityChecker *>(si_->getStateValidityChecker().get());
        sceneChecker_ = sceneValidity != nullptr ? sceneValidity->checker() : nullptr;
        if (proofLevel_ == "certified" && !sceneChecker_)
            throw ompl::Exception(getName(), "proof_level 'certified' needs a scene's problem (its sphere model); "
                                             "this validity checker is not a scene's: use 'vertices'");
        deviceChecker_.reset();
        shareCheckers_.clear();
        try
        {
            attachDevice();  // resolves devices: a missing one is an error here
        }
        catch (const std::invalid_argument &e)
        {
            throw ompl::Exception(getName(), e.what());
        }
        if (prm_)
            return;
        // PRM runs on a space of its own with the same dimension, bounds and names (states are
        // interchangeable): setting up a second SpaceInformation on the user's space would set
        // that space up again and replace its default projection under its registered
        // parameters, which OMPL's benchmark then reads (a crash seen with PRM in the same run).
        const unsigned dim = si_->getStateDimension();
        auto ownSpace = std::make_shared<ob::RealVectorStateSpace>(dim);
        ownSpace->setBounds(space->getBounds());
        for (unsigned i = 0; i < dim; ++i)
            ownSpace->setDimensionName(i, space->getDimensionName(i));
        recordingSi_ = std::make_shared<ob::SpaceInformation>(ownSpace);
        recorder_ = std::make_shared<detail::RecordingValidityChecker>(recordingSi_, si_->getStateValidityChecker(),
                                                                       si_->getStateDimension());
        recordingSi_->setStateValidityChecker(recorder_);
        recordingSi_->setStateValidityCheckingResolution(si_->getStateValidityCheckingResolution());
        recordingSi_->setup();
        prm_ = std::make_shared<detail::RoadmapPRM>(recordingSi_);
        const unsigned n = si_->getStateDimension();
        offsetFraction_.resize(n);
        ompl::RNG rng;
        for (unsigned i = 0; i < n; ++i)
            offsetFraction_(i) = rng.uniformReal(0.0, 1.0);
    }

    void InfeasibilityPRM::resolveShareDevices()
    {
        shareDevices_.clear();
        if (backend_ == "cpu")
            return;
        const cuda::DeviceReport report = cuda::queryDevices();
        if (!report.devices.empty())
            shareDevices_ = cuda::resolveDeviceList(devices_, static_cast<int>(report.devices.size()));
    }

    void InfeasibilityPRM::attachDevice()
    {
        // backend and devices may have been set since setup.
        resolveShareDevices();
        // Values at fine vertices on the GPU for any problem, generic checkers included.
        useDeviceTracing_ = !shareDevices_.empty();
        if (!useDeviceTracing_ || !sceneChecker_ || deviceCheckerFailed_ ||
            (deviceChecker_ && deviceChecker_->device() != shareDevices_[0]))
        {
            deviceChecker_.reset();
            shareCheckers_.clear();
        }
        deviceCheckerFailed_ = false;
        if (!useDeviceTracing_ || !sceneChecker_)
            return;
        if (!deviceChecker_)
            deviceChecker_ = std::make_unique<cuda::DeviceCollisionChecker>(sceneChecker_->scene(), shareDevices_[0]);
        for (const int device : shareDevices_)
            if (checkerOn(device) == nullptr)
                shareCheckers_.push_back(std::make_unique<cuda::DeviceCollisionChecker>(sceneChecker_->scene(), device));
    }

    cuda::DeviceCollisionChecker *InfeasibilityPRM::checkerOn(int device) const
    {
        if (deviceChecker_ && deviceChecker_->device() == device)
            return deviceChecker_.get();
        for (const auto &checker : shareCheckers_)
            if (checker->device() == device)
                return checker.get();
        return nullptr;
    }

    void InfeasibilityPRM::deviceFailed(const std::exception &error, const char *what)
    {
        lastDeviceError_ = std::string(what) + ": " + error.what();
        if (backend_ == "cuda")
        {
            OMPL_ERROR("%s: %s; backend 'cuda': the solve ends", getName().c_str(), lastDeviceError_.c_str());
            throw;
        }
        OMPL_ERROR("%s: %s; this solve goes on on the CPU", getName().c_str(), lastDeviceError_.c_str());
    }

    const std::string &InfeasibilityPRM::getLastDeviceError() const
    {
        return lastDeviceError_;
    }

    const char *InfeasibilityPRM::getStage() const
    {
        return stage_.load();
    }

    void InfeasibilityPRM::clear()
    {
        ob::Planner::clear();
        if (prm_)
            prm_->clear();
        if (recorder_)
            recorder_->clear();
        traceCollisions_->clear();
        sampledCollisions_->clear();
        previousManifold_.reset();
        proof_.reset();
        refusedProof_.reset();
        cycles_ = 0;
        gammaBoost_ = 1.0;
        supportVectors_ = tracedEdges_ = freePoints_ = innerMilestones_ = 0;
        freePlacement_ = {};
        lastGamma_ = 0.0;
        lastLambda_ = 0.0;
        innerSide_.clear();
        timeRoadmap_ = timeLearn_ = timeSeeds_ = timeTriangulate_ = timeCheck_ = timeToProof_ = 0;
        lastDeviceError_.clear();
    }

    std::shared_ptr<const proof::InfeasibilityProof> InfeasibilityPRM::getProof() const
    {
        return proof_;
    }

    std::shared_ptr<const proof::InfeasibilityProof> InfeasibilityPRM::getRefusedProof() const
    {
        return refusedProof_;
    }

    ob::PlannerStatus InfeasibilityPRM::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        Cycle cycle;
        cycle.solveStart = Clock::now();
        proof_.reset();
        const unsigned n = si_->getStateDimension();
        const auto &bounds = si_->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
        cycle.lower = Eigen::Map<const Eigen::VectorXd>(bounds.low.data(), n);
        cycle.width = Eigen::Map<const Eigen::VectorXd>(bounds.high.data(), n) - cycle.lower;
        if (pdef_->getStartStateCount() == 0)
            return ob::PlannerStatus::INVALID_START;
        const ob::State *start = pdef_->getStartState(0);
        if (!si_->satisfiesBounds(start) || !si_->isValid(start))
            return ob::PlannerStatus::INVALID_START;
        const auto *goalState = dynamic_cast<const ob::GoalState *>(pdef_->getGoal().get());
        if (goalState != nullptr && (!si_->satisfiesBounds(goalState->getState()) || !si_->isValid(goalState->getState())))
            return ob::PlannerStatus::INVALID_GOAL;
        cycle.start = Eigen::Map<const Eigen::VectorXd>(start->as<ob::RealVectorStateSpace::StateType>()->values, n);
        cycle.startUnit = (cycle.start - cycle.lower).cwiseQuotient(cycle.width);
        if (goalState != nullptr)
        {
            cycle.goal = Eigen::Map<const Eigen::VectorXd>(
                goalState->getState()->as<ob::RealVectorStateSpace::StateType>()->values, n);
            cycle.goalUnit = (cycle.goal - cycle.lower).cwiseQuotient(cycle.width);
        }

        // The user may change start or goal between solves: PRM's query follows each time (its
        // roadmap stays; PRM re-adds start and goal as milestones).
        auto internal = std::make_shared<ob::ProblemDefinition>(recordingSi_);
        for (unsigned s = 0; s < pdef_->getStartStateCount(); ++s)
            internal->addStartState(pdef_->getStartState(s));
        internal->setGoal(pdef_->getGoal());
        prm_->setProblemDefinition(internal);
        if (!prm_->isSetup())
            prm_->setup();
        // The stage reads "idle" again on every way out of this solve.
        struct StageReset
        {
            std::atomic<const char *> &stage;
            ~StageReset()
            {
                stage = "idle";
            }
        } stageReset{stage_};
        try
        {
            // A CUDA error in an earlier solve dropped the GPU objects; this solve tries again.
            attachDevice();
        }
        catch (const cuda::CudaError &e)
        {
            lastDeviceError_ = std::string("the GPU objects could not be made again: ") + e.what();
            OMPL_ERROR("%s: %s", getName().c_str(), lastDeviceError_.c_str());
            if (backend_ == "cuda")
                return ob::PlannerStatus::ABORT;
            deviceChecker_.reset();
            shareCheckers_.clear();
            useDeviceTracing_ = false;
        }
        catch (const std::invalid_argument &e)
        {
            // devices, set since setup, names a device this host lacks.
            OMPL_ERROR("%s: %s", getName().c_str(), e.what());
            return ob::PlannerStatus::ABORT;
        }
        while (!ptc())
        {
            ++cycles_;
            stage_ = "roadmap";
            const auto t = Clock::now();
            const ob::PlannerStatus status = prm_->solve(
                ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(roadmapSlice_)));
            timeRoadmap_ += since(t);
            if (status == ob::PlannerStatus::EXACT_SOLUTION)
            {
                auto *found = prm_->getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
                auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
                for (const ob::State *s : found->getStates())
                    path->append(s);
                pdef_->addSolutionPath(path, false, 0.0, getName());
                return ob::PlannerStatus::EXACT_SOLUTION;
            }
            // PRM leaves approximate paths in its own problem definition; none reach the user's.
            prm_->getProblemDefinition()->clearSolutionPaths();
            if (status == ob::PlannerStatus::INVALID_START || status == ob::PlannerStatus::INVALID_GOAL)
                return status;
            // A proof separates one start from one goal state; other queries only plan.
            if (goalState == nullptr || pdef_->getStartStateCount() != 1 || ptc())
                continue;
            bool proven = false;
            try
            {
                proven = runCycle(ptc, cycle);
            }
            catch (const cuda::CudaError &)
            {
                // Backend "cuda" and the GPU failed (deviceFailed logged why): nothing of the
                // cycle was kept, the roadmap is as the last slice left it.
                prm_->getProblemDefinition()->clearSolutionPaths();
                return ob::PlannerStatus::ABORT;
            }
            report();
            if (proven)
            {
                pdef_->clearSolutionPaths();
                timeToProof_ = since(cycle.solveStart);
                return ob::PlannerStatus::INFEASIBLE;
            }
        }
        return ob::PlannerStatus::TIMEOUT;
    }

    bool InfeasibilityPRM::runCycle(const ob::PlannerTerminationCondition &ptc, Cycle &cycle)
    {
        const int n = static_cast<int>(si_->getStateDimension());
        freePlacement_ = {};
        std::vector<std::vector<double>> startSide, goalSide, rest;
        prm_->components(startSide, goalSide, rest);
        if (innerSamples_ > 0 && !ptc())
        {
            // The component with fewer milestones may be a pocket PRM's uniform samples rarely
            // hit: sample around it, whichever class it then trains as (inner_class).
            const auto t0 = Clock::now();
            learning::PocketSampling sampling;
            sampling.count = static_cast<std::size_t>(innerSamples_);
            sampling.seed = rng_.uniformInt(0, std::numeric_limits<int>::max());
            const bool nearStart = learning::startIsInner(learning::InnerClassRule::Fewer, startSide, goalSide,
                                                          cycle.lower, cycle.width);
            const auto near =
                learning::samplesNearClass(nearStart ? startSide : goalSide, cycle.lower, cycle.width, sampling);
            addSamples(near, cycle, ptc);
            startSide.clear();
            goalSide.clear();
            rest.clear();
            prm_->components(startSide, goalSide, rest);
            timeRoadmap_ += since(t0);
        }
        stage_ = "learn";
        const bool innerIsStart = learning::startIsInner(innerClass_, startSide, goalSide, cycle.lower, cycle.width);
        std::vector<std::vector<double>> &inner = innerIsStart ? startSide : goalSide;
        std::vector<std::vector<double>> &outer = rest;
        innerSide_ = innerIsStart ? "start" : "goal";
        innerMilestones_ = inner.size();
        const auto &other = innerIsStart ? goalSide : startSide;
        outer.insert(outer.end(), other.begin(), other.end());
        const auto invalid = recorder_->invalidStates();
        auto t = Clock::now();  // labelling and thinning count as learning
        std::size_t sampledOuter = 0;  // the colliding manifold points go last
        std::optional<learning::NearestFreeClass> freeClass;  // the free samples only
        if (collidingLabels_ == "nearest" || svmGammaRule_ == "gap")
            freeClass.emplace(inner, outer, cycle.lower, cycle.width);
        const double freeGap = svmGammaRule_ == "gap" ? freeClass->gapQuantile(gapQuantile) : 0.0;
        if (collidingLabels_ == "nearest")
        {
            // Each colliding sample joins the class of its nearest free sample (medial_labels.h).
            for (const std::vector<double> &q : invalid)
                (freeClass->nearerToInner(q) ? inner : outer).push_back(q);
            sampledOuter = outer.size();
            for (const detail::CollisionMemory *memory : {traceCollisions_.get(), sampledCollisions_.get()})
                for (const std::vector<double> &q : memory->kept())
                    (freeClass->nearerToInner(q) ? inner : outer).push_back(q);
        }
        else
        {
            outer.insert(outer.end(), invalid.begin(), invalid.end());
            sampledOuter = outer.size();
            for (const detail::CollisionMemory *memory : {traceCollisions_.get(), sampledCollisions_.get()})
                outer.insert(outer.end(), memory->kept().begin(), memory->kept().end());
        }
        outcome_ = "no classes yet";
        if (inner.empty() || outer.empty())
            return false;

        learning::TrainingCaps caps;
        caps.nearestFirst = collidingLabels_ == "nearest";
        caps.innerBoundaryFirst = innerThinning_ == "boundary";
        caps.inner = static_cast<std::size_t>(svmInnerRows_);
        caps.outer = static_cast<std::size_t>(svmOuterRows_);
        learning::TrainingSet training =
            learning::selectTrainingSet(inner, outer, cycle.lower, cycle.width, caps, sampledOuter);
        // A proof needs M(start) and M(goal) of opposite signs, but thinning may drop both rows,
        // and far from every row a narrow kernel leaves M at its bias, one sign at both: the
        // gamma boost that follows narrows it further (seen with the gap rule on the point robot).
        const Eigen::VectorXd &startUnit = cycle.startUnit, &goalUnit = cycle.goalUnit;
        learning::keepRow(training.inner, innerIsStart ? startUnit : goalUnit);
        learning::keepRow(training.outer, innerIsStart ? goalUnit : startUnit);
        learning::SvmOptions svm;
        svm.gamma = svmGamma_;
        if (svmGamma_ <= 0.0 && svmGammaRule_ == "gap" && std::isfinite(freeGap) && freeGap > 0.0)
        {
            // Half the band's width at its thinnest quarter as the kernel's half-value width:
            // the surface can then bend inside the band (docs/planner.md, "Thin pockets").
            const double halfWidth = std::clamp(0.5 * freeGap, minGapKernelWidth, maxGapKernelWidth);
            svm.gamma = gammaBoost_ * std::log(2.0) / (halfWidth * halfWidth);
        }
        svm.gammaFactor = gammaBoost_;
        svm.C = svmC_;
        svm.shouldStop = [&ptc] { return ptc(); };
        if (svmWarmStart_ && previousManifold_)
            svm.warmStart = &*previousManifold_;
        const learning::LearnedManifold learned = learning::learnManifold(training.inner, training.outer, svm);
        timeLearn_ += since(t);
        if (!learned.stopped)
            previousManifold_ = learned.function;
        outcome_ = "stopped while learning";
        if (learned.stopped)
            return false;
        supportVectors_ = static_cast<std::size_t>(learned.function.supportVectorCount());
        lastGamma_ = learned.gamma;
        const double mStart = learned.function.value(startUnit), mGoal = learned.function.value(goalUnit);
        outcome_ = "start and goal on one side";
        if (!(mStart * mGoal < 0.0))
            gammaBoost_ = std::min(gammaBoost_ * 2.0, maxGammaBoost);
        if (!(mStart * mGoal < 0.0) || ptc())
            return false;

        LevelTrace level;
        // Seeds start from training rows of both classes (the outer ones nearest the inner class
        // among them), so they land on every side of the surface.
        const auto perClass = static_cast<std::size_t>(seedsPerCycle_ / 2 + 1);
        const Eigen::MatrixXd fromInner = everyStride(training.inner, perClass);
        const Eigen::MatrixXd fromOuter = everyStride(training.outer, perClass);
        level.seedStarts.resize(fromInner.rows() + fromOuter.rows(), n);
        level.seedStarts << fromInner, fromOuter;
        // Automatic lambda: a few fine simplices across the gap between the classes, so that
        // a pocket around a handful of samples is still crossed by fine edges, and a few across
        // the kernel's width, which bounds how sharply the surface bends.
        const double kernelWidth = std::sqrt(std::log(2.0) / learned.gamma);
        level.lambda =
            lambda_ > 0.0 ? lambda_
                          : std::clamp(std::min(training.medianGap, kernelWidth) / 3.0, minAutoLambda, maxAutoLambda);
        level.innerIsStart = innerIsStart;
        // A proof refused by certification for chords through free space on one side is traced
        // again at a level shifted away from them, with the same training (planner/level_search.h).
        detail::LevelSearch levels;
        // The refused surfaces of this training, where patches may start.
        struct Refusal
        {
            proof::PatchStart start;
            double shift;  // the level it was traced at (patches keep it)
        };
        std::vector<Refusal> refusals;
        // The shifted levels of this training that met free space at a few vertices only.
        std::vector<proof::Overshoot> overshoots;
        for (int retrace = 0;; ++retrace)
        {
            // The learned function itself at M = 0; a copy with its bias moved at a shifted level.
            std::optional<manifold::RbfFunction> shifted;
            if (levels.shift() != 0.0)
                shifted.emplace(learned.function.withBias(learned.function.bias() + levels.shift()));
            const manifold::RbfFunction &surface = shifted ? *shifted : learned.function;
            level.shift = levels.shift();
            level.chooseLambda = retrace == 0;
            level.retracesLeft = proofLevel_ == "certified" && retrace < levelRetraces_;
            const LevelOutcome outcome = traceLevel(ptc, cycle, surface, level);
            if (outcome == LevelOutcome::Proof)
                return true;
            if (ptc())
                return false;
            if (outcome == LevelOutcome::Refused)
                refusals.push_back(Refusal{{surface, level.failures, level.certification}, level.shift});
            if (outcome == LevelOutcome::FreePoints && level.freeVertices)
                overshoots.push_back(proof::Overshoot{surface, std::move(*level.freeVertices), level.shift});
            const bool again = !level.retracesLeft                  ? false
                               : outcome == LevelOutcome::Refused   ? levels.refused(level.failures.values)
                               : outcome == LevelOutcome::FreePoints ? retrace > 0 && levels.tooFar()
                                                                     : false;
            if (!again)
                break;
            report();
        }
        // Where no one level is certified, each refused level in turn is patched at its failures
        // round after round, then each shifted level that met free space at a few vertices is
        // pulled back there, as `ompl_infeas certify` does (proof::patchFromEach, pullBackEach).
        if ((refusals.empty() && overshoots.empty()) || patchRounds_ == 0 || ptc())
            return false;
        proof::PatchOptions patching;
        patching.halfWidth = patchWidth_ * level.lambda;
        patching.shape = manifold::patchShapeNamed(patchShape_).value();  // checked by setPatchShape
        level.retracesLeft = false;
        level.chooseLambda = false;  // the patched surface keeps the scale its patches were sized for
        const auto traceRound = [&](const manifold::RbfFunction &patched, int round) -> proof::PatchRoundResult {
            if (ptc())
                return {};
            report();
            level.patchRound = round;
            const LevelOutcome outcome = traceLevel(ptc, cycle, patched, level);
            if (outcome == LevelOutcome::Proof)
                return {true, std::nullopt};
            // Patches that move a surface into free space at a few vertices went too far there:
            // a patch round steps back there, a pull-back round goes on there (proof/patch_rounds.h).
            if (outcome == LevelOutcome::FreePoints && level.freeVertices)
                return {false, std::nullopt, std::move(*level.freeVertices)};
            if (outcome != LevelOutcome::Refused)
                return {};
            return {false, proof::PatchStart{patched, level.failures, level.certification}};
        };
        const auto begin = [&](const Refusal &refusal) {
            level.shift = refusal.shift;
            return !ptc();
        };
        if (proof::patchFromEach(refusals, patchRounds_, patching, begin, traceRound) >= 0)
            return true;
        const auto beginPullBack = [&](const proof::Overshoot &overshoot) {
            level.shift = overshoot.shift;
            level.pullingBack = true;
            return !ptc();
        };
        return proof::pullBackEach(overshoots, patchRounds_, patching, beginPullBack, traceRound) >= 0;
    }

    InfeasibilityPRM::LevelOutcome InfeasibilityPRM::traceLevel(const ob::PlannerTerminationCondition &ptc,
                                                                Cycle &cycle, const manifold::RbfFunction &surface,
                                                                LevelTrace &level)
    {
        const int n = static_cast<int>(si_->getStateDimension());
        const Eigen::VectorXd &startUnit = cycle.startUnit, &goalUnit = cycle.goalUnit;
        const double mStart = surface.value(startUnit), mGoal = surface.value(goalUnit);
        const std::string where = (level.shift == 0.0 ? std::string() : "level M = " + formatLevel(-level.shift) + ": ") +
                                  (level.pullingBack ? "pulled back: " : "") +
                                  (level.patchRound == 0 ? std::string()
                                                         : "patch round " + std::to_string(level.patchRound) + " (" +
                                                               std::to_string(surface.patchCount()) + " patches): ");
        outcome_ = where + "start and goal on one side";
        // The inner class trains as M > 0, and a proof claims its side by that sign.
        if (!(mStart * mGoal < 0.0) || !((level.innerIsStart ? mStart : mGoal) > 0.0))
            return LevelOutcome::Other;

        auto t = Clock::now();
        stage_ = "seeds";
        const tracing::BoundsBox unit{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n)};
        const Eigen::MatrixXd seeds = learning::sampleSeeds(surface, level.seedStarts, unit);
        timeSeeds_ += since(t);
        outcome_ = where + "no seeds";
        if (seeds.rows() == 0 || ptc())
            return LevelOutcome::Other;

        t = Clock::now();
        stage_ = "triangulate";
        double &lambda = level.lambda;
        tracing::TracingOptions tracingOptions;
        tracingOptions.threads = static_cast<unsigned>(threads_);
        tracingOptions.refinePoints = refineTolerance_ > 0.0;
        if (refineTolerance_ > 0.0)
            tracingOptions.refineTolerance = refineTolerance_;
        tracingOptions.shouldStop = [&ptc] { return ptc(); };
        // In five and six dimensions a scale that suits the small scenes (the default 0.01, or
        // the gap rule's) can give a surface of tens of millions of edges, minutes of one cycle;
        // pilot traces at coarser scales predict the count, and lambda is coarsened to the
        // budget (tracing/edge_budget.h, docs/planner.md). edge_budget = 0 traces at lambda.
        // With the CUDA backend the traces themselves (the pilots and batch triangulation's
        // coarse trace) run on the device too, with the CPU's results (cuda/tracer.h).
        std::unique_ptr<cuda::DeviceTracer> deviceTracer;
        if (useDeviceTracing_)
        {
            try
            {
                deviceTracer = std::make_unique<cuda::DeviceTracer>(surface.view(), shareDevices_[0]);
                if (memoryCapMb_ > 0.0)
                    deviceTracer->setMemoryCap(static_cast<std::size_t>(memoryCapMb_ * 1024.0 * 1024.0));
                tracingOptions.traceWith = [&deviceTracer](const coxeter::CoxeterTriangulation &triangulation,
                                                           const Eigen::MatrixXd &from, const tracing::BoundsBox &box,
                                                           const tracing::TracingOptions &plain) {
                    return deviceTracer->trace(triangulation, from, box, plain);
                };
            }
            catch (const cuda::CudaError &e)
            {
                deviceFailed(e, "GPU tracing unavailable, tracing on the CPU");
            }
        }
        // A shifted level keeps the first level's scale: its surface is the same one moved a
        // little, and the pilots would cost a trace.
        if (edgeBudget_ > 0.0 && level.chooseLambda)
        {
            auto chooseLambda = [&] {
                return tracing::lambdaWithinEdgeBudget(surface, seeds, unit, lambda,
                                                       static_cast<std::size_t>(edgeBudget_), pilotLambda,
                                                       offsetFraction_, tracingOptions);
            };
            tracing::EdgeBudgetChoice choice;
            try
            {
                choice = chooseLambda();
            }
            catch (const cuda::CudaError &e)
            {
                deviceFailed(e, "GPU tracing failed, tracing again on the CPU");
                tracingOptions.traceWith = nullptr;
                choice = chooseLambda();
            }
            lambda = choice.lambda;
            if (ptc())
            {
                timeTriangulate_ += since(t);
                outcome_ = where + "trace cut short";
                return LevelOutcome::Other;
            }
        }
        lastLambda_ = lambda;
        const Eigen::VectorXd offset = offsetFraction_ * (lambda * subdivision_);
        const auto fine = coxeter::CoxeterTriangulation::coxeter(n, lambda, offset);
        tracing::BatchOptions batch;
        batch.k = subdivision_;
        batch.batchSize = 256;  // small batches: the termination condition is polled per batch
        batch.threads = static_cast<unsigned>(threads_);
        // Points are checked batch by batch as they are traced: once enough are free the cycle
        // cannot end in a proof, so the rest of the trace would only cost time.
        const unsigned workers = resolveThreadCount(static_cast<unsigned>(threads_));
        std::vector<std::vector<double>> freeFound;
        traceCollisions_->beginTrace(traceSeed());
        double checkSeconds = 0.0;
        // The budget's prediction can be far off (a surface coarser than the coarsest pilot
        // truncates it: 55 million edges at lambda 0.08 on ur5_6dof_ball), so a trace that runs
        // to a few budgets is cut short: its points are checked, it is no proof.
        std::size_t pointsSeen = 0;
        const std::size_t traceCap = edgeBudget_ > 0.0 ? static_cast<std::size_t>(traceCapBudgets * edgeBudget_)
                                                       : std::numeric_limits<std::size_t>::max();
        if (edgeBudget_ > 0.0)
            tracingOptions.maxEdges = std::min(tracingOptions.maxEdges, traceCap);
        auto checkBatch = [&](const double *points, std::size_t count, const std::uint8_t *collides) {
            const auto checkStart = Clock::now();
            stage_ = "check";
            std::vector<double> configurations(count * n);
            for (std::size_t k = 0; k < count; ++k)
                for (int i = 0; i < n; ++i)
                    configurations[k * n + i] = cycle.lower(i) + points[k * n + i] * cycle.width(i);
            // Verdicts of the fused device check when the subdivider made them, else checked now.
            const std::vector<std::uint8_t> valid = collides != nullptr ? insideUnitBox(points, collides, count, n)
                                                                        : checkPoints(points, configurations.data(),
                                                                                      count, workers);
            for (std::size_t k = 0; k < count; ++k)
            {
                std::vector<double> q(configurations.begin() + static_cast<std::ptrdiff_t>(k * n),
                                      configurations.begin() + static_cast<std::ptrdiff_t>((k + 1) * n));
                if (valid[k] != 0)
                {
                    if (freeFound.size() < maxFreeMilestones)
                        freeFound.push_back(std::move(q));
                }
                else
                    traceCollisions_->offer(std::move(q));
            }
            checkSeconds += since(checkStart);
            // Polled here too (the check itself is not): a stop ends the trace, which is then
            // truncated, no proof.
            const bool stop = ptc();
            stage_ = "triangulate";
            pointsSeen += count;
            return stop || freeFound.size() >= maxFreeMilestones || pointsSeen > traceCap;
        };
        batch.afterBatch = checkBatch;
        // With the CUDA backend the fine stage of batch triangulation (values at the template's
        // points, crossing edges and points) runs on the device and finds what the CPU would,
        // in the same order. A template too large for the device falls back to device values
        // only; a CUDA error ends the GPU's part for this planner and the cycle's trace is
        // redone on the CPU.
        // With several devices (the devices parameter) each takes a share of every batch, with
        // one device's result (planner/device_subdivision.h).
        std::unique_ptr<detail::DeviceSubdivision> deviceSubdivision;
        std::unique_ptr<cuda::DeviceRbfEvaluator> deviceFunction;
        if (useDeviceTracing_)
        {
            try
            {
                std::vector<cuda::DeviceCollisionChecker *> checkers;
                for (const int device : shareDevices_)
                    checkers.push_back(deviceCheckerFailed_ ? nullptr : checkerOn(device));
                deviceSubdivision = std::make_unique<detail::DeviceSubdivision>(
                    surface.view(), cuda::subdivisionGeometry(fine, subdivision_, unit), shareDevices_,
                    checkers, cycle.lower.data(), cycle.width.data(),
                    static_cast<std::size_t>(memoryCapMb_ * 1024.0 * 1024.0));
                // A device launch wants many simplices; the stop is still polled per batch.
                deviceSubdivision->attach(batch, 4096);
            }
            catch (const cuda::CudaError &e)
            {
                OMPL_WARN("%s: GPU subdivision unavailable (%s); fine vertex values on the GPU", getName().c_str(),
                          e.what());
                try
                {
                    deviceFunction = std::make_unique<cuda::DeviceRbfEvaluator>(surface.view(), shareDevices_[0]);
                    batch.evaluateValues = [&deviceFunction](const double *points, std::size_t count, double *out) {
                        deviceFunction->values(points, count, out);
                    };
                }
                catch (const cuda::CudaError &e2)
                {
                    deviceFailed(e2, "GPU evaluation unavailable, tracing on the CPU");
                    useDeviceTracing_ = false;
                }
            }
        }
        tracing::BatchTriangulation traced;
        try
        {
            traced = tracing::batchTriangulate(surface, fine, seeds, unit, tracingOptions, batch);
        }
        catch (const cuda::CudaError &e)
        {
            deviceFailed(e, "GPU batch triangulation failed, tracing again on the CPU");
            useDeviceTracing_ = false;
            freeFound.clear();
            traceCollisions_->beginTrace(traceSeed());
            checkSeconds = 0.0;
            tracingOptions.traceWith = nullptr;
            batch.evaluateValues = nullptr;
            batch.subdivideBatch = nullptr;
            batch.uncoveredBatch = nullptr;
            batch.batchSize = 256;
            traced = tracing::batchTriangulate(surface, fine, seeds, unit, tracingOptions, batch);
        }
        timeTriangulate_ += since(t) - checkSeconds;
        timeCheck_ += checkSeconds;
        tracedEdges_ = traced.fine.edges.size();

        // Free points go into the roadmap on the solve thread, between PRM slices; the invalid
        // ones join the outer class of the next training.
        const auto t2 = Clock::now();
        stage_ = "roadmap";
        freePlacement_ = addMilestones(freeFound, ptc);
        traceCollisions_->commitTrace();
        timeCheck_ += since(t2);
        if (freePointSamples_ > 0 && !freeFound.empty() && !ptc())
        {
            // One free point says only that the surface crossed free space there; the samples
            // around it show the next training how far that free space reaches and where the
            // obstacle is, so the next surface moves off it rather than a lattice step aside.
            const auto t3 = Clock::now();
            learning::PocketSampling sampling;
            sampling.count = std::min(maxFreePointSamples,
                                      static_cast<std::size_t>(freePointSamples_) * freeFound.size());
            sampling.minRadius = freePointMinRadius;
            sampling.maxRadius = freePointMaxRadius;
            sampling.seed = rng_.uniformInt(0, std::numeric_limits<int>::max());
            addSamples(learning::samplesNearClass(freeFound, cycle.lower, cycle.width, sampling), cycle, ptc);
            timeRoadmap_ += since(t3);
        }
        freePoints_ += freeFound.size();
        // A shifted level whose whole trace met free space at a few vertices may be pulled back
        // there (proof::runPullBackRounds), a patch round steps back there (runPatchRounds); a
        // trace stopped early has not shown them all.
        level.freeVertices.reset();
        if ((level.shift != 0.0 || level.patchRound > 0) && patchRounds_ > 0 && !freeFound.empty() && !traced.stoppedEarly &&
            !traced.fine.truncated && freeFound.size() <= proof::mostPulledBackVertices)
        {
            std::vector<Eigen::VectorXd> unitPoints;
            for (const std::vector<double> &q : freeFound)
                unitPoints.emplace_back(
                    (Eigen::Map<const Eigen::VectorXd>(q.data(), n) - cycle.lower).cwiseQuotient(cycle.width));
            level.freeVertices = proof::sitesAsking(std::move(unitPoints), surface, -level.shift);
        }
        if (!freeFound.empty())
        {
            outcome_ = where + std::to_string(freeFound.size()) + " free points returned" +
                       (traced.stoppedEarly ? " (trace stopped early)" : "");
            return LevelOutcome::FreePoints;
        }
        outcome_ = where + (traced.fine.truncated ? "trace cut short" : "empty trace");
        if (traced.fine.truncated || traced.fine.edges.empty())
            return LevelOutcome::Other;

        const tracing::Separation separation =
            tracing::countCrossings(surface, fine, traced.fine.edges, startUnit, goalUnit);
        outcome_ = where + (separation.decided ? "not separated" : "separation undecided");
        if (!separation.separated())
            return LevelOutcome::Other;

        auto p = std::make_shared<proof::InfeasibilityProof>();
        p->dimension = n;
        p->lower = cycle.lower;
        p->width = cycle.width;
        const manifold::RbfView view = surface.view();
        p->supportVectors = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            view.supportVectors, view.count, view.dimension);
        p->coefficients = Eigen::Map<const Eigen::VectorXd>(view.coefficients, view.count);
        p->gamma = view.gamma;
        p->bias = view.bias;
        p->patchCentres = surface.patchCentres();
        p->patchCoefficients = surface.patchCoefficients();
        p->patchGamma = surface.patchGamma();
        p->patchShape = surface.patchShape();
        p->lambda = lambda;
        p->k = subdivision_;
        p->matrix = fine.matrix();
        p->offset = fine.offset();
        p->edges = traced.fine.edges;
        p->points = traced.fine.points;
        p->start = cycle.start;
        p->goal = cycle.goal;
        p->valueAtStart = mStart;
        p->valueAtGoal = mGoal;
        p->innerSide = level.innerIsStart ? "start" : "goal";
        p->crossings = separation.crossings;
        p->cycles = cycles_;
        // Soundness first: the claim leaves the planner only if an independent check agrees.
        stage_ = "verify";
        const proof::ProofVerdict verdict =
            proof::verifyProof(*p, [this](const double *q) { return validConfiguration(q); });
        outcome_ = where + "proof rejected by verifyProof";
        if (!verdict.valid)
        {
            for (const std::string &reason : verdict.reasons)
                OMPL_ERROR("%s: proof rejected by verifyProof: %s", getName().c_str(), reason.c_str());
            return LevelOutcome::Other;
        }
        if (proofLevel_ == "certified" && !certify(*p, cycle, level, ptc))
        {
            // Kept by pointer: a 6-D proof is hundreds of megabytes.
            if (!refusedProof_ || proof::fewerFailures(level.certification, refusal_))
            {
                refusedProof_ = p;
                refusal_ = level.certification;
            }
            outcome_ = where + outcome_;
            return LevelOutcome::Refused;
        }
        proof_ = p;
        outcome_ = where + "proof";
        return LevelOutcome::Proof;
    }

    void InfeasibilityPRM::addSamples(const std::vector<std::vector<double>> &configurations, const Cycle &cycle,
                                      const ob::PlannerTerminationCondition &ptc)
    {
        const std::size_t n = si_->getStateDimension();
        std::vector<double> flat(configurations.size() * n), unit(configurations.size() * n);
        for (std::size_t k = 0; k < configurations.size(); ++k)
            for (std::size_t i = 0; i < n; ++i)
            {
                const auto d = static_cast<Eigen::Index>(i);
                flat[k * n + i] = configurations[k][i];
                unit[k * n + i] = (configurations[k][i] - cycle.lower(d)) / cycle.width(d);
            }
        const std::vector<std::uint8_t> valid = checkPoints(unit.data(), flat.data(), configurations.size(),
                                                            resolveThreadCount(static_cast<unsigned>(threads_)));
        std::vector<std::vector<double>> free, colliding;
        for (std::size_t k = 0; k < configurations.size(); ++k)
            (valid[k] != 0 ? free : colliding).push_back(configurations[k]);
        addMilestones(free, ptc);
        keepCollisions(colliding);
    }

    MilestonePlacement InfeasibilityPRM::addMilestones(const std::vector<std::vector<double>> &free,
                                                       const ob::PlannerTerminationCondition &ptc)
    {
        std::vector<detail::RoadmapPRM::Vertex> added;
        added.reserve(free.size());
        ob::State *state = si_->allocState();
        double *values = state->as<ob::RealVectorStateSpace::StateType>()->values;
        for (const std::vector<double> &q : free)
        {
            // Each milestone is connected by PRM (motion checks at the scene's fine step): 2,000
            // of them in 6-D took seconds, so the termination condition is polled here too.
            if (ptc())
                break;
            std::copy(q.begin(), q.end(), values);
            added.push_back(prm_->addFreeMilestone(state));
        }
        si_->freeState(state);
        return prm_->place(added);
    }

    bool InfeasibilityPRM::certify(proof::InfeasibilityProof &p, const Cycle &cycle, LevelTrace &level,
                                   const ob::PlannerTerminationCondition &ptc)
    {
        // The scene's model (its held-joint slack included, as verify has it), in the space's bounds.
        proof::CertificationModel model = proof::certificationModel(sceneChecker_->scene());
        model.lower = cycle.lower;
        model.upper = cycle.lower + cycle.width;
        proof::CertificationOptions options;
        options.threads = static_cast<unsigned>(threads_);
        // As a trace stops at this many free points; with a retrace to come, a sample of the
        // failures is enough to say which way the level should move.
        options.maxFailures = level.retracesLeft ? levelProbeFailures : maxFreeMilestones;
        options.examples = options.maxFailures;
        options.retryFacets = static_cast<std::size_t>(retryFacets_);
        options.shouldStop = [&ptc] { return ptc(); };
        // With the CUDA backend the traced edges and their facets are examined on the first device
        // first; the verdicts are the CPU's (proof/piece_certifier.h, edge_precheck.h), and where
        // no examiner can be made the CPU examines them all.
        if (useDeviceTracing_)
        {
            options.edgeExaminer = cuda::deviceEdgeExaminer(shareDevices_.front());
            options.batchExaminer = cuda::deviceFacetExaminer(shareDevices_.front());
        }
        const auto t = Clock::now();
        stage_ = "certify";
        const proof::FacetCertification c = proof::certifyFacets(p, model, options);
        timeCheck_ += since(t);
        if (c.complete())
        {
            p.level = "certified";
            return true;
        }
        outcome_ = "proof not certified: " + proof::describe(c);
        level.failures = proof::patchSites(p, c);
        // The probed targets are read only by patches (none without patch rounds).
        if (patchTarget_ == "probe" && patchRounds_ > 0)
        {
            Eigen::VectorXd q;
            proof::probePatchTargets(
                level.failures, p.function(),
                [&](const Eigen::VectorXd &u) {
                    q = cycle.lower + u.cwiseProduct(cycle.width);
                    return !validConfiguration(q.data());
                },
                proof::probeOptionsFor(p.lambda, patchWidth_));
        }
        level.certification = c;
        std::vector<std::vector<double>> colliding;
        std::vector<std::vector<double>> free =
            detail::freeNear(c.uncertifiedExamples, cycle.width,
                              [this](const double *q) { return validConfiguration(q); }, rng_, 16, colliding);
        for (const Eigen::VectorXd &q : c.freeExamples)
            free.emplace_back(q.data(), q.data() + q.size());
        addMilestones(free, ptc);
        keepCollisions(colliding);
        freePoints_ += free.size();
        return false;
    }

    void InfeasibilityPRM::keepCollisions(const std::vector<std::vector<double>> &colliding)
    {
        // "first" keeps everything in one store, the traces' and the sampled alike; "recent"
        // keeps the sampled ones whole (a reservoir as large as the memory) beside the traces'.
        detail::CollisionMemory &memory = keptCollisions_ == "first" ? *traceCollisions_ : *sampledCollisions_;
        memory.beginTrace(0);
        for (const std::vector<double> &q : colliding)
            memory.offer(q);
        memory.commitTrace();
    }

    std::uint64_t InfeasibilityPRM::traceSeed()
    {
        // Only "recent" draws (its reservoir): "first" leaves the planner's random stream as it was.
        return keptCollisions_ == "recent" ? static_cast<std::uint64_t>(rng_.uniformInt(0, std::numeric_limits<int>::max()))
                                           : 0;
    }

    void InfeasibilityPRM::setKeptCollisions(const std::string &policy)
    {
        keptCollisions_ = detail::checkedChoice(getName(), "kept_collisions", policy, {"first", "recent"});
        const auto p = policy == "first" ? detail::CollisionMemory::Policy::first : detail::CollisionMemory::Policy::recent;
        traceCollisions_->setPolicy(p);
        sampledCollisions_->setPolicy(p);
    }

    const std::string &InfeasibilityPRM::getKeptCollisions() const
    {
        return keptCollisions_;
    }

    std::vector<std::uint8_t> InfeasibilityPRM::checkPoints(const double *unitPoints, const double *configurations,
                                                             std::size_t count, unsigned workers)
    {
        const std::size_t n = si_->getStateDimension();
        std::vector<std::uint8_t> valid(count, 0);
        if (sceneChecker_)
        {
            const double *q = configurations;
            std::vector<std::uint8_t> collides(count, 1);
            bool done = false;
            if (deviceChecker_ && !deviceCheckerFailed_)
            {
                try
                {
                    deviceChecker_->checkBatch(q, count, collides.data());
                    done = true;
                }
                catch (const cuda::CudaError &e)
                {
                    // The CPU checker gives the same verdicts. The device checker stays until
                    // the next solve: a device subdivider of this cycle may still point to it.
                    deviceCheckerFailed_ = true;
                    deviceFailed(e, "GPU collision checks failed, checking on the CPU");
                }
            }
            if (!done)
                sceneChecker_->checkBatch(q, count, collides.data(), nullptr, workers);
            // The planner's bounds, not only the scene's limits (a user may have narrowed them).
            return insideUnitBox(unitPoints, collides.data(), count, static_cast<int>(n));
        }
        parallelFor(
            count, workers,
            [&](std::size_t begin, std::size_t end, std::size_t) {
                for (std::size_t k = begin; k < end; ++k)
                    valid[k] = validConfiguration(configurations + k * n) ? 1 : 0;
            },
            64);
        return valid;
    }

    bool InfeasibilityPRM::validConfiguration(const double *q) const
    {
        // Outside the bounds is invalid: the joint limits are obstacles for the proof.
        ob::State *state = si_->allocState();
        std::copy(q, q + si_->getStateDimension(), state->as<ob::RealVectorStateSpace::StateType>()->values);
        const bool valid = si_->satisfiesBounds(state) && si_->isValid(state);
        si_->freeState(state);
        return valid;
    }

    void InfeasibilityPRM::setSvmGammaRule(const std::string &rule)
    {
        svmGammaRule_ = detail::checkedChoice(getName(), "svm_gamma_rule", rule, {"scale", "gap"});
    }

    std::string InfeasibilityPRM::getSvmGammaRule() const
    {
        return svmGammaRule_;
    }

    void InfeasibilityPRM::setSvmWarmStart(bool warm)
    {
        svmWarmStart_ = warm;
    }

    bool InfeasibilityPRM::getSvmWarmStart() const
    {
        return svmWarmStart_;
    }

    void InfeasibilityPRM::setInnerSamples(int count)
    {
        innerSamples_ = detail::checkedAtLeast(getName(), "inner_samples", count, 0);
    }

    int InfeasibilityPRM::getInnerSamples() const
    {
        return innerSamples_;
    }

    void InfeasibilityPRM::setFreePointSamples(int count)
    {
        freePointSamples_ = detail::checkedAtLeast(getName(), "free_point_samples", count, 0);
    }

    int InfeasibilityPRM::getFreePointSamples() const
    {
        return freePointSamples_;
    }

    void InfeasibilityPRM::setInnerThinning(const std::string &rule)
    {
        innerThinning_ = detail::checkedChoice(getName(), "inner_thinning", rule, {"even", "boundary"});
    }

    const std::string &InfeasibilityPRM::getInnerThinning() const
    {
        return innerThinning_;
    }

    void InfeasibilityPRM::setSvmInnerRows(int rows)
    {
        svmInnerRows_ = detail::checkedAtLeast(getName(), "svm_inner_rows", rows, 1);
    }

    int InfeasibilityPRM::getSvmInnerRows() const
    {
        return svmInnerRows_;
    }

    void InfeasibilityPRM::setSvmOuterRows(int rows)
    {
        svmOuterRows_ = detail::checkedAtLeast(getName(), "svm_outer_rows", rows, 1);
    }

    int InfeasibilityPRM::getSvmOuterRows() const
    {
        return svmOuterRows_;
    }

    void InfeasibilityPRM::setProofLevel(const std::string &level)
    {
        if (!proof::isProofLevel(level))
            throw ompl::Exception(getName(), "proof_level must be 'vertices' or 'certified', got '" + level + "'");
        proofLevel_ = level;
    }

    const std::string &InfeasibilityPRM::getProofLevel() const
    {
        return proofLevel_;
    }

    void InfeasibilityPRM::setLevelRetraces(int retraces)
    {
        levelRetraces_ = detail::checkedAtLeast(getName(), "level_retraces", retraces, 0);
    }

    int InfeasibilityPRM::getLevelRetraces() const
    {
        return levelRetraces_;
    }

    void InfeasibilityPRM::setPatchRounds(int rounds)
    {
        patchRounds_ = detail::checkedAtLeast(getName(), "patch_rounds", rounds, 0);
    }

    int InfeasibilityPRM::getPatchRounds() const
    {
        return patchRounds_;
    }

    void InfeasibilityPRM::setRetryFacets(int facets)
    {
        retryFacets_ = detail::checkedBetween(getName(), "retry_facets", facets, 0,
                                              static_cast<int>(proof::kMostRetryFacets));
    }

    int InfeasibilityPRM::getRetryFacets() const
    {
        return retryFacets_;
    }

    void InfeasibilityPRM::setPatchWidth(double width)
    {
        patchWidth_ = detail::checkedFinite(getName(), "patch_width", width, 0.0, true);
    }

    double InfeasibilityPRM::getPatchWidth() const
    {
        return patchWidth_;
    }

    void InfeasibilityPRM::setPatchTarget(const std::string &target)
    {
        patchTarget_ = detail::checkedChoice(getName(), "patch_target", target, {"value", "probe"});
    }

    const std::string &InfeasibilityPRM::getPatchTarget() const
    {
        return patchTarget_;
    }

    void InfeasibilityPRM::setPatchShape(const std::string &shape)
    {
        patchShape_ = detail::checkedChoice(getName(), "patch_shape", shape, {"gaussian", "wendland"});
    }

    const std::string &InfeasibilityPRM::getPatchShape() const
    {
        return patchShape_;
    }

    void InfeasibilityPRM::setCycleCallback(std::function<void(const CycleReport &)> callback)
    {
        cycleCallback_ = std::move(callback);
    }

    void InfeasibilityPRM::report() const
    {
        if (!cycleCallback_)
            return;
        CycleReport r;
        r.cycle = cycles_;
        r.milestones = prm_ ? prm_->milestoneCount() : 0;
        r.invalidSamples = recorder_ ? recorder_->invalidStates().size() : 0;
        r.supportVectors = supportVectors_;
        r.innerSide = innerSide_;
        r.innerMilestones = innerMilestones_;
        r.freePlacement = freePlacement_;
        r.gamma = lastGamma_;
        r.lambda = lastLambda_;
        r.tracedEdges = tracedEdges_;
        r.freePoints = freePoints_;
        r.roadmap = timeRoadmap_;
        r.learn = timeLearn_;
        r.seeds = timeSeeds_;
        r.triangulate = timeTriangulate_;
        r.check = timeCheck_;
        r.outcome = outcome_;
        cycleCallback_(r);
    }

    void InfeasibilityPRM::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        if (prm_)
            prm_->getPlannerData(data);
        data.properties["proof found BOOLEAN"] = proof_ ? "1" : "0";
        data.properties["time to proof REAL"] = std::to_string(proof_ ? timeToProof_ : 0.0);
        data.properties["cycles INTEGER"] = std::to_string(cycles_.load());
        data.properties["support vectors INTEGER"] = std::to_string(supportVectors_);
        data.properties["traced edges INTEGER"] = std::to_string(tracedEdges_);
        data.properties["intersection points INTEGER"] = std::to_string(tracedEdges_);
        data.properties["free points returned INTEGER"] = std::to_string(freePoints_);
        data.properties["time roadmap REAL"] = std::to_string(timeRoadmap_);
        data.properties["time learn REAL"] = std::to_string(timeLearn_);
        data.properties["time seeds REAL"] = std::to_string(timeSeeds_);
        data.properties["time triangulate REAL"] = std::to_string(timeTriangulate_);
        data.properties["time check REAL"] = std::to_string(timeCheck_);
        // One line without semicolons: OMPL's benchmark log separates values with them.
        std::string deviceError = lastDeviceError_;
        std::replace_if(deviceError.begin(), deviceError.end(), [](char c) { return c == ';' || c == '\n'; }, ',');
        data.properties["last device error STRING"] = deviceError;
    }

    void InfeasibilityPRM::setLambda(double lambda)
    {
        // 0 asks for the automatic scale; a negative value was read as 0 before, in silence.
        lambda_ = detail::checkedFinite(getName(), "lambda", lambda, 0.0);
    }
    double InfeasibilityPRM::getLambda() const
    {
        return lambda_;
    }
    void InfeasibilityPRM::setSubdivision(int k)
    {
        subdivision_ = detail::checkedAtLeast(getName(), "subdivision", k, 1);
    }
    int InfeasibilityPRM::getSubdivision() const
    {
        return subdivision_;
    }
    void InfeasibilityPRM::setSvmGamma(double gamma)
    {
        svmGamma_ = detail::checkedFinite(getName(), "svm_gamma", gamma, 0.0);
    }
    double InfeasibilityPRM::getSvmGamma() const
    {
        return svmGamma_;
    }
    void InfeasibilityPRM::setSvmC(double c)
    {
        svmC_ = detail::checkedFinite(getName(), "svm_c", c, 0.0, true);
    }
    double InfeasibilityPRM::getSvmC() const
    {
        return svmC_;
    }
    void InfeasibilityPRM::setSeedsPerCycle(int seeds)
    {
        seedsPerCycle_ = detail::checkedAtLeast(getName(), "seeds_per_cycle", seeds, 1);
    }
    int InfeasibilityPRM::getSeedsPerCycle() const
    {
        return seedsPerCycle_;
    }
    void InfeasibilityPRM::setRoadmapSlice(double seconds)
    {
        roadmapSlice_ = detail::checkedFinite(getName(), "roadmap_slice", seconds, 0.0);
    }
    double InfeasibilityPRM::getRoadmapSlice() const
    {
        return roadmapSlice_;
    }
    void InfeasibilityPRM::setBackend(const std::string &backend)
    {
        backend_ = detail::checkedChoice(getName(), "backend", backend, {"auto", "cpu", "cuda"});
    }
    std::string InfeasibilityPRM::getBackend() const
    {
        return backend_;
    }
    void InfeasibilityPRM::setDevices(const std::string &devices)
    {
        try
        {
            devices_ = cuda::parseDeviceList(devices);
        }
        catch (const std::invalid_argument &e)
        {
            throw ompl::Exception(getName(), e.what());
        }
    }
    std::string InfeasibilityPRM::getDevices() const
    {
        return cuda::deviceListName(devices_);
    }
    void InfeasibilityPRM::setInnerClass(const std::string &rule)
    {
        const std::optional<learning::InnerClassRule> parsed = learning::innerClassRule(
            detail::checkedChoice(getName(), "inner_class", rule, {"fewer", "spread", "start", "goal"}));
        innerClass_ = *parsed;
    }
    std::string InfeasibilityPRM::getInnerClass() const
    {
        return learning::innerClassRuleName(innerClass_);
    }
    void InfeasibilityPRM::setCollidingLabels(const std::string &labels)
    {
        collidingLabels_ = detail::checkedChoice(getName(), "colliding_labels", labels, {"outer", "nearest"});
    }
    std::string InfeasibilityPRM::getCollidingLabels() const
    {
        return collidingLabels_;
    }
    void InfeasibilityPRM::setEdgeBudget(double edges)
    {
        edgeBudget_ = detail::checkedFinite(getName(), "edge_budget", edges, 0.0);
    }

    double InfeasibilityPRM::getEdgeBudget() const
    {
        return edgeBudget_;
    }

    void InfeasibilityPRM::setMemoryCap(double megabytes)
    {
        memoryCapMb_ = detail::checkedFinite(getName(), "memory_cap_mb", megabytes, 0.0);
    }
    double InfeasibilityPRM::getMemoryCap() const
    {
        return memoryCapMb_;
    }
    void InfeasibilityPRM::setRefineTolerance(double tolerance)
    {
        refineTolerance_ = detail::checkedFinite(getName(), "refine_tolerance", tolerance, 0.0);
    }
    double InfeasibilityPRM::getRefineTolerance() const
    {
        return refineTolerance_;
    }
    void InfeasibilityPRM::setThreads(int threads)
    {
        threads_ = detail::checkedAtLeast(getName(), "threads", threads, 0);
    }
    int InfeasibilityPRM::getThreads() const
    {
        return threads_;
    }
}  // namespace ompl_infeas
