// Writing a picture or the viewer, shared by `render` and `prove --render`.
#ifndef OMPL_INFEAS_CLI_RENDER_OUTPUT_H
#define OMPL_INFEAS_CLI_RENDER_OUTPUT_H

#include <string>

#include "ompl_infeas/render/picture.h"

namespace ompl_infeas::cli
{
    /// \brief .svg or .png: a picture; .html: the viewer (robot scenes or any other). Throws
    /// render::RenderError naming the file and what was expected.
    void writeRenderOutput(const render::PictureInput &input, const std::string &file, render::View view);
}  // namespace ompl_infeas::cli

#endif
