#include "render_output.h"

#include <algorithm>
#include <cctype>

#include "data_dir.h"
#include "ompl_infeas/render/canvas.h"
#include "ompl_infeas/render/viewer_html.h"

namespace ompl_infeas::cli
{
    void writeRenderOutput(const render::PictureInput &input, const std::string &file, render::View view)
    {
        std::string lower = file;
        std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
        const bool html = lower.size() >= 5 && lower.compare(lower.size() - 5, 5, ".html") == 0;
        if (html)
            render::writeViewer(input, dataDirectory() + "/three.min.js", file);
        else
            render::renderPicture(input, file, view);
    }
}  // namespace ompl_infeas::cli
