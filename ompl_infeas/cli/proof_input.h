// A saved proof and the scene it is checked against, as verify and certify read them.
#ifndef OMPL_INFEAS_CLI_PROOF_INPUT_H
#define OMPL_INFEAS_CLI_PROOF_INPUT_H

#include <string>

#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/proof_scene.h"

namespace ompl_infeas::cli
{
    struct ProofInput
    {
        proof::InfeasibilityProof proof;
        /// The scene with the proof's held joints held, and whether each is inert.
        proof::ProofScene held;
        /// The proof's start and goal are the scene's (those of its joints that are not held).
        bool sameProblem{false};
    };

    /// Loads both files. Throws (scene::SceneError, proof::ProofFileError, std::invalid_argument)
    /// with a message naming the file when either cannot be read, when a held joint is not one
    /// of the scene's or when the dimensions disagree: the proof is then of another problem.
    ProofInput loadProofInput(const std::string &sceneFile, const std::string &proofFile);

    /// The certification model of the input's scene, and options whose slack also covers how far
    /// a held joint may move a sphere (twice its distance from the axis).
    proof::CertificationModel heldModel(const ProofInput &input, proof::CertificationOptions &options);
}  // namespace ompl_infeas::cli

#endif
