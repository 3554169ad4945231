#include "ompl_infeas/render/zero_set.h"

#include <cstddef>

namespace ompl_infeas::render
{
    std::vector<std::array<double, 4>> zeroSegments(const std::vector<double> &nodeValues, int columns, int rows,
                                                    double x0, double y0, double x1, double y1)
    {
        std::vector<std::array<double, 4>> segments;
        const double dx = (x1 - x0) / columns, dy = (y1 - y0) / rows;
        auto at = [&](int c, int r) { return nodeValues[static_cast<std::size_t>(r) * (columns + 1) + c]; };
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < columns; ++c)
            {
                // Corners counter-clockwise from the lower left, and the crossing on each side.
                const double v[4] = {at(c, r), at(c + 1, r), at(c + 1, r + 1), at(c, r + 1)};
                const double px[4] = {x0 + c * dx, x0 + (c + 1) * dx, x0 + (c + 1) * dx, x0 + c * dx};
                const double py[4] = {y0 + r * dy, y0 + r * dy, y0 + (r + 1) * dy, y0 + (r + 1) * dy};
                std::array<double, 2> cross[4];
                int found = 0;
                for (int s = 0; s < 4; ++s)
                {
                    const int e = (s + 1) % 4;
                    if ((v[s] > 0.0) == (v[e] > 0.0))
                        continue;
                    const double t = v[s] / (v[s] - v[e]);
                    cross[found] = {px[s] + t * (px[e] - px[s]), py[s] + t * (py[e] - py[s])};
                    ++found;
                }
                if (found == 2)
                    segments.push_back({cross[0][0], cross[0][1], cross[1][0], cross[1][1]});
                else if (found == 4)
                {
                    // A saddle: the mean's sign says whether corner 0 joins corner 2's region.
                    const bool centrePositive = (v[0] + v[1] + v[2] + v[3]) > 0.0;
                    const bool firstPositive = v[0] > 0.0;
                    if (centrePositive == firstPositive)
                    {
                        segments.push_back({cross[0][0], cross[0][1], cross[1][0], cross[1][1]});
                        segments.push_back({cross[2][0], cross[2][1], cross[3][0], cross[3][1]});
                    }
                    else
                    {
                        segments.push_back({cross[3][0], cross[3][1], cross[0][0], cross[0][1]});
                        segments.push_back({cross[1][0], cross[1][1], cross[2][0], cross[2][1]});
                    }
                }
            }
        return segments;
    }
}  // namespace ompl_infeas::render
