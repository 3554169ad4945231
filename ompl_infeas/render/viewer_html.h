#ifndef OMPL_INFEAS_RENDER_VIEWER_HTML_H
#define OMPL_INFEAS_RENDER_VIEWER_HTML_H

#include <string>

#include "ompl_infeas/render/picture.h"

namespace ompl_infeas::render
{
    /// \brief The scene's data for the viewer, as JSON: obstacles (type, size, pose) and frames
    /// (start, goal and up to \e maxProofFrames proof points, each the robot's world spheres and
    /// a label with the verdict).
    std::string viewerJson(const PictureInput &input, std::size_t maxProofFrames = 40);

    /// \brief Writes a self-contained HTML viewer of a robot scene to \e file: three.js (read
    /// from \e threeJsFile, the vendored three.min.js) inlined, so that the page works opened
    /// from disk without a network. Throws RenderError naming the file that cannot be read or
    /// written.
    void writeViewer(const PictureInput &input, const std::string &threeJsFile, const std::string &file);
}  // namespace ompl_infeas::render

#endif
