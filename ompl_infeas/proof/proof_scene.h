#ifndef OMPL_INFEAS_PROOF_PROOF_SCENE_H
#define OMPL_INFEAS_PROOF_PROOF_SCENE_H

/// \file
/// \brief The problem a proof is a proof of: the scene, less the joints the proof holds.

#include <memory>
#include <string>
#include <vector>

#include "ompl_infeas/proof/infeasibility_proof.h"
#include "ompl_infeas/scene/scene.h"

namespace ompl_infeas::proof
{
    /// \brief A scene with a proof's held joints held (scene/inert_joints.h).
    struct ProofScene
    {
        /// The scene of the proof's dimension: the given one, or it with the held joints held
        /// (its heldSphereSlack covers how far holding the inert ones may move a sphere).
        std::shared_ptr<const scene::Scene> scene;
        /// One line per held joint that moves collision geometry in the given scene: each makes
        /// the proof invalid there, whatever the rest of it shows.
        std::vector<std::string> notInert;
    };

    /// \brief The scene \e p is to be checked against. Throws scene::SceneError when a held joint
    /// is not an active joint of \e scene (the proof is of another problem).
    ProofScene proofScene(const std::shared_ptr<const scene::Scene> &scene, const InfeasibilityProof &p);
}  // namespace ompl_infeas::proof

#endif
