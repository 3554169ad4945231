#ifndef OMPL_INFEAS_RENDER_ZERO_SET_H
#define OMPL_INFEAS_RENDER_ZERO_SET_H

#include <array>
#include <vector>

namespace ompl_infeas::render
{
    /// \brief The zero set of a function sampled on a grid of (columns + 1) x (rows + 1) nodes
    /// (row-major, row 0 at y0) over [x0, x1] x [y0, y1], as line segments {xa, ya, xb, yb}
    /// (marching squares with linear interpolation; saddles resolved by the cell's mean).
    std::vector<std::array<double, 4>> zeroSegments(const std::vector<double> &nodeValues, int columns, int rows,
                                                    double x0, double y0, double x1, double y1);
}  // namespace ompl_infeas::render

#endif
