#ifndef OMPL_INFEAS_PROOF_PROOF_INPUT_H
#define OMPL_INFEAS_PROOF_PROOF_INPUT_H

/// \file
/// \brief A saved proof and the scene it is checked against, as verify, certify and the proof
/// benchmarks read them.

#include <string>

#include "ompl_infeas/proof/facet_certification.h"
#include "ompl_infeas/proof/proof_scene.h"

namespace ompl_infeas::proof
{
    /// \brief A proof file read with its scene file.
    struct ProofInput
    {
        InfeasibilityProof proof;
        /// The scene with the proof's held joints held, and whether each is inert.
        ProofScene held;
        /// The proof's start and goal are the scene's (those of its joints that are not held).
        bool sameProblem{false};
    };

    /// \brief Loads both files. Throws (scene::SceneError, proof::ProofFileError, std::invalid_argument)
    /// with a message naming the file when either cannot be read, when a held joint is not one
    /// of the scene's or when the dimensions disagree: the proof is then of another problem.
    ProofInput loadProofInput(const std::string &sceneFile, const std::string &proofFile);

    /// \brief Throws std::invalid_argument, naming \e sceneFile and each joint, when a joint the
    /// proof holds moves collision geometry there: for tools that measure a proof rather than
    /// judge it, which would otherwise measure another problem.
    void requireInertHeldJoints(const ProofInput &input, const std::string &sceneFile);
}  // namespace ompl_infeas::proof

#endif
