#ifndef OMPL_INFEAS_RENDER_PICTURE_STYLE_H
#define OMPL_INFEAS_RENDER_PICTURE_STYLE_H

#include <string>
#include <utility>
#include <vector>

#include "ompl_infeas/render/canvas.h"

namespace ompl_infeas::render::style
{
    // One palette for both pictures, so that a colour means the same thing in each.
    inline const Colour obstacle{0.45, 0.47, 0.50, 1.0};
    inline const Colour obstacleOutline{0.25, 0.26, 0.28, 1.0};
    inline const Colour roadmapEdge{0.55, 0.70, 0.90, 0.35};
    inline const Colour roadmapVertex{0.25, 0.45, 0.80, 0.6};
    inline const Colour manifold{0.55, 0.15, 0.65, 1.0};
    inline const Colour pointColliding{0.85, 0.15, 0.10, 0.9};
    inline const Colour pointFree{0.10, 0.65, 0.20, 1.0};
    inline const Colour start{0.10, 0.30, 0.90, 1.0};
    inline const Colour goal{0.95, 0.60, 0.05, 1.0};
    inline const Colour ghost{0.40, 0.40, 0.40, 0.18};
    inline const Colour text{0.1, 0.1, 0.1, 1.0};

    /// \brief A legend row at page height \e y: a dot of each colour and its label.
    inline void legend(Canvas &canvas, double x, double y, const std::vector<std::pair<Colour, std::string>> &items)
    {
        for (const auto &[colour, label] : items)
        {
            canvas.pageDot(x + 6, y, 12, colour);
            canvas.text(x + 16, y + 4, label, 12, text);
            x += 24 + 7.0 * static_cast<double>(label.size());
        }
    }
}  // namespace ompl_infeas::render::style

#endif
