#include "ompl_infeas/proof/proof_input.h"

#include <memory>
#include <stdexcept>

#include "ompl_infeas/proof/proof_file.h"

namespace ompl_infeas::proof
{
    ProofInput loadProofInput(const std::string &sceneFile, const std::string &proofFile)
    {
        const auto scene = std::make_shared<const scene::Scene>(scene::loadScene(sceneFile));
        ProofInput in;
        in.proof = loadProof(proofFile);
        in.held = proofScene(scene, in.proof);
        const scene::Scene &s = *in.held.scene;
        if (in.proof.dimension != s.dimension())
            throw std::invalid_argument(
                proofFile + " is a " + std::to_string(in.proof.dimension) + "-D proof; " + sceneFile + " has " +
                std::to_string(scene->dimension()) + " active joints" +
                (in.proof.heldJoints.empty() ? std::string()
                                             : ", " + std::to_string(s.dimension()) + " once the held joints are held"));
        const Eigen::VectorXd start = Eigen::Map<const Eigen::VectorXd>(s.start.data(), s.dimension());
        const Eigen::VectorXd goal = Eigen::Map<const Eigen::VectorXd>(s.goal.data(), s.dimension());
        in.sameProblem = in.proof.start.isApprox(start, 0.0) && in.proof.goal.isApprox(goal, 0.0);
        return in;
    }

    void requireInertHeldJoints(const ProofInput &input, const std::string &sceneFile)
    {
        if (input.held.notInert.empty())
            return;
        std::string why = sceneFile + ": the proof is not one of this scene's problem";
        for (const std::string &line : input.held.notInert)
            why += "; " + line;
        throw std::invalid_argument(why);
    }
}  // namespace ompl_infeas::proof
