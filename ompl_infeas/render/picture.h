#ifndef OMPL_INFEAS_RENDER_PICTURE_H
#define OMPL_INFEAS_RENDER_PICTURE_H

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "ompl_infeas/proof/infeasibility_proof.h"
#include "ompl_infeas/scene/scene.h"

namespace ompl_infeas::render
{
    /// \brief A roadmap to draw: configurations and the index pairs of its edges.
    struct Roadmap
    {
        std::vector<std::vector<double>> vertices;
        std::vector<std::pair<std::size_t, std::size_t>> edges;
    };

    /// \brief What a picture shows: the scene, and optionally a proof and a roadmap (either may
    /// be null). The pointers must stay valid during the call.
    struct PictureInput
    {
        const scene::Scene *scene{nullptr};
        const proof::InfeasibilityProof *proof{nullptr};
        const Roadmap *roadmap{nullptr};
    };

    /// \brief Which space a picture draws: the configuration space (2- and 3-DoF: the obstacle
    /// region on a grid, the roadmap, the learned manifold's zero set, the proof points coloured
    /// by verdict; 3-DoF as three slices through the goal), or the workspace (three orthographic
    /// views of the obstacles and the robot's spheres at start, goal and a few proof points).
    /// Automatic picks the configuration space up to 3 DoF.
    enum class View
    {
        Automatic,
        ConfigurationSpace,
        Workspace
    };

    /// \brief Parses "auto", "cspace" or "workspace"; false for anything else.
    bool parseView(const std::string &text, View &view);

    /// \brief Draws the picture into \e file (.svg or .png). Throws RenderError naming the file,
    /// or for a configuration-space view of a scene with more than 3 DoF.
    void renderPicture(const PictureInput &input, const std::string &file, View view = View::Automatic);

    /// \brief The two pictures' parts, for renderPicture.
    void renderConfigurationSpace(const PictureInput &input, const std::string &file);
    void renderWorkspace(const PictureInput &input, const std::string &file);

    /// \brief Whether each proof point collides (true) under the scene's own checker.
    std::vector<bool> proofVerdicts(const scene::Scene &scene, const proof::InfeasibilityProof &proof);
}  // namespace ompl_infeas::render

#endif
