// One run of the point robot's enclosed room at proof_level certified, with the planner's other
// parameters set by name: the planner tests of shifted and patched levels make several, since
// PRM's time slices make a seed's run differ under load.
#ifndef OMPL_INFEAS_TESTS_SUPPORT_CERTIFIED_ROOM_RUN_H
#define OMPL_INFEAS_TESTS_SUPPORT_CERTIFIED_ROOM_RUN_H

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch_test_macros.hpp>
#include <ompl/util/RandomNumbers.h>

#include "ompl_infeas/planner/infeasibility_prm.h"
#include "ompl_infeas/scene/ompl_setup.h"
#include "test_time.h"

namespace test_support
{
    struct CertifiedRoomRun
    {
        std::shared_ptr<const ompl_infeas::proof::InfeasibilityProof> proof;
        std::vector<std::string> outcomes;  // each cycle's, in order
        /// getRefusedProof() after the run: set when certification refused a proof on the way.
        std::shared_ptr<const ompl_infeas::proof::InfeasibilityProof> refused;
    };

    /// \brief Solves \e sceneFile (an infeasible scene) with OMPL's seed \e seed. Requires a proof
    /// or the time limit: a run that PRM's time slices sent down a slow path under load ends
    /// without a proof (run.proof empty), and the callers go on to their next seed. Tests check
    /// what a proof is, not how soon it comes.
    inline CertifiedRoomRun certifiedRun(const std::string &sceneFile, int seed,
                                         const std::vector<std::pair<std::string, std::string>> &params)
    {
        ompl::RNG::setSeed(seed);
        auto setup = ompl_infeas::scene::makeSimpleSetup(sceneFile);
        auto planner = std::make_shared<ompl_infeas::InfeasibilityPRM>(setup->getSpaceInformation());
        REQUIRE(planner->params().setParam("proof_level", "certified"));
        for (const auto &[name, value] : params)
            REQUIRE(planner->params().setParam(name, value));
        CertifiedRoomRun run;
        planner->setCycleCallback(
            [&run](const ompl_infeas::CycleReport &r) { run.outcomes.push_back(r.outcome); });
        setup->setPlanner(planner);
        const ompl::base::PlannerStatus status = setup->solve(proofSeconds(60.0));
        INFO("seed " << seed << ": " << status.asString());
        REQUIRE((status == ompl::base::PlannerStatus::INFEASIBLE || status == ompl::base::PlannerStatus::TIMEOUT));
        if (status == ompl::base::PlannerStatus::TIMEOUT)
            return run;
        run.proof = planner->getProof();
        REQUIRE(run.proof);
        REQUIRE(!run.outcomes.empty());
        // A refusal on the way leaves its proof, at level vertices, for `ompl_infeas certify`.
        run.refused = planner->getRefusedProof();
        for (const std::string &outcome : run.outcomes)
            if (outcome.find("proof not certified") != std::string::npos)
                REQUIRE(run.refused);
        if (run.refused)
            REQUIRE(run.refused->level == "vertices");
        return run;
    }
}  // namespace test_support

#endif
