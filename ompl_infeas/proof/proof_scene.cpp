#include "ompl_infeas/proof/proof_scene.h"

#include "ompl_infeas/scene/inert_joints.h"

namespace ompl_infeas::proof
{
    ProofScene proofScene(const std::shared_ptr<const scene::Scene> &scene, const InfeasibilityProof &p)
    {
        ProofScene out;
        out.scene = scene;
        if (p.heldJoints.empty())
            return out;
        const std::vector<int> held = scene::jointIndices(*scene, p.heldJoints);
        for (const int j : held)
        {
            const scene::JointMotion motion = scene::jointMotion(*scene, j);
            if (!motion.inert)
                out.notInert.push_back("the held joint '" + scene->robot.jointNames[j] +
                                       "' moves collision geometry: " + motion.why);
        }
        out.scene = std::make_shared<const scene::Scene>(scene::holdJoints(*scene, held));
        return out;
    }
}  // namespace ompl_infeas::proof
