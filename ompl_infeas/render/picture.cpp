#include "ompl_infeas/render/picture.h"

#include "ompl_infeas/render/canvas.h"
#include "ompl_infeas/scene/kinematic_chain.h"

namespace ompl_infeas::render
{
    bool parseView(const std::string &text, View &view)
    {
        if (text == "auto")
            view = View::Automatic;
        else if (text == "cspace")
            view = View::ConfigurationSpace;
        else if (text == "workspace")
            view = View::Workspace;
        else
            return false;
        return true;
    }

    void renderPicture(const PictureInput &input, const std::string &file, View view)
    {
        if (input.scene == nullptr)
            throw RenderError(file + ": no scene to draw");
        const int n = input.scene->dimension();
        if (view == View::Automatic)
            view = n <= 3 ? View::ConfigurationSpace : View::Workspace;
        if (view == View::ConfigurationSpace && (n < 2 || n > 3))
            throw RenderError(file + ": the configuration-space view needs 2 or 3 DoF; " + input.scene->name +
                              " has " + std::to_string(n) + " (use the workspace view)");
        if (input.proof != nullptr && input.proof->dimension != n)
            throw RenderError(file + ": the proof is for " + std::to_string(input.proof->dimension) +
                              " DoF, the scene has " + std::to_string(n));
        if (view == View::ConfigurationSpace)
            renderConfigurationSpace(input, file);
        else
            renderWorkspace(input, file);
    }

    std::vector<bool> proofVerdicts(const scene::Scene &scene, const proof::InfeasibilityProof &proof)
    {
        const auto view = scene.view();
        const std::size_t count = proof.points.size() / static_cast<std::size_t>(proof.dimension);
        std::vector<bool> collides(count);
        for (std::size_t k = 0; k < count; ++k)
        {
            const Eigen::VectorXd q = proof.toConfiguration(proof.points.data() + k * proof.dimension);
            collides[k] = !scene.withinLimits(q.data()) || scene::configurationCollides(view, q.data());
        }
        return collides;
    }
}  // namespace ompl_infeas::render
