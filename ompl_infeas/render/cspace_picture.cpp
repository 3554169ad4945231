// The configuration-space picture of a 2- or 3-DoF scene (see picture.h).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ompl_infeas/render/canvas.h"
#include "ompl_infeas/render/picture.h"
#include "ompl_infeas/render/picture_style.h"
#include "ompl_infeas/render/zero_set.h"
#include "ompl_infeas/scene/kinematic_chain.h"

namespace ompl_infeas::render
{
    namespace
    {
        constexpr int grid = 240;           // obstacle raster and manifold samples per axis
        constexpr double panelPixels = 520;
        constexpr double margin = 40;
        constexpr double minPageWidth = 1000;
        constexpr std::size_t maxRoadmapItems = 2500;

        // One slice: the two axes drawn, the others held at the goal's values.
        struct Slice
        {
            int a, b;
        };

        std::string axisName(const scene::Scene &s, int i)
        {
            return i < static_cast<int>(s.robot.jointNames.size()) ? s.robot.jointNames[i] : "q" + std::to_string(i);
        }

        void drawSlice(Canvas &canvas, const PictureInput &in, const Slice &slice, const std::vector<bool> &verdicts)
        {
            const scene::Scene &s = *in.scene;
            const int n = s.dimension();
            const auto view = s.view();
            const double ax0 = s.robot.lower[slice.a], ax1 = s.robot.upper[slice.a];
            const double by0 = s.robot.lower[slice.b], by1 = s.robot.upper[slice.b];
            std::vector<double> q(s.goal);

            // Obstacle region: a raster of cell centres, top row first.
            std::vector<unsigned char> rgba(static_cast<std::size_t>(grid) * grid * 4, 255);
            for (int r = 0; r < grid; ++r)
                for (int c = 0; c < grid; ++c)
                {
                    q[slice.a] = ax0 + (c + 0.5) / grid * (ax1 - ax0);
                    q[slice.b] = by1 - (r + 0.5) / grid * (by1 - by0);
                    if (scene::configurationCollides(view, q.data()))
                    {
                        unsigned char *p = rgba.data() + 4 * (static_cast<std::size_t>(r) * grid + c);
                        p[0] = static_cast<unsigned char>(255 * style::obstacle.r);
                        p[1] = static_cast<unsigned char>(255 * style::obstacle.g);
                        p[2] = static_cast<unsigned char>(255 * style::obstacle.b);
                    }
                }
            canvas.clipToPanel();  // proof points may lie up to a simplex outside the limits
            canvas.image(rgba, grid, grid, ax0, by0, ax1, by1);

            // The slab of configurations counted as "in" this slice (3-DoF): a fiftieth of the
            // held axes' ranges, or two fine simplices when the proof's are coarser.
            auto inSlab = [&](const double *config) {
                for (int i = 0; i < n; ++i)
                {
                    if (i == slice.a || i == slice.b)
                        continue;
                    double thickness = 0.02;
                    if (in.proof != nullptr)
                        thickness = std::max(thickness, 2.0 * in.proof->lambda);
                    const double w = s.robot.upper[i] - s.robot.lower[i];
                    if (std::abs(config[i] - s.goal[i]) > thickness * w)
                        return false;
                }
                return true;
            };

            if (in.roadmap != nullptr)
            {
                // A roadmap of tens of thousands of milestones would hide everything: an evenly
                // spread subset of its edges and vertices shows its extent.
                const auto &v = in.roadmap->vertices;
                const auto &e = in.roadmap->edges;
                const std::size_t edgeStride = std::max<std::size_t>(1, e.size() / maxRoadmapItems);
                for (std::size_t k = 0; k < e.size(); k += edgeStride)
                {
                    const auto &[from, to] = e[k];
                    if (n == 2 || (inSlab(v[from].data()) && inSlab(v[to].data())))
                        canvas.line(v[from][slice.a], v[from][slice.b], v[to][slice.a], v[to][slice.b],
                                    style::roadmapEdge, 0.5);
                }
                const std::size_t vertexStride = std::max<std::size_t>(1, v.size() / maxRoadmapItems);
                for (std::size_t k = 0; k < v.size(); k += vertexStride)
                    if (inSlab(v[k].data()))
                        canvas.dot(v[k][slice.a], v[k][slice.b], 1.8, style::roadmapVertex);
            }

            if (in.proof != nullptr)
            {
                const proof::InfeasibilityProof &p = *in.proof;
                // The learned manifold's zero set, sampled in unit coordinates on the slice.
                const manifold::RbfFunction f = p.function();
                std::vector<double> units(static_cast<std::size_t>(grid + 1) * (grid + 1) * n);
                Eigen::VectorXd held = p.toUnit(Eigen::Map<const Eigen::VectorXd>(s.goal.data(), n));
                for (int r = 0; r <= grid; ++r)
                    for (int c = 0; c <= grid; ++c)
                    {
                        double *u = units.data() + (static_cast<std::size_t>(r) * (grid + 1) + c) * n;
                        for (int i = 0; i < n; ++i)
                            u[i] = held(i);
                        u[slice.a] = (ax0 + static_cast<double>(c) / grid * (ax1 - ax0) - p.lower(slice.a)) /
                                     p.width(slice.a);
                        u[slice.b] = (by0 + static_cast<double>(r) / grid * (by1 - by0) - p.lower(slice.b)) /
                                     p.width(slice.b);
                    }
                std::vector<double> values(static_cast<std::size_t>(grid + 1) * (grid + 1));
                f.values(units.data(), values.size(), values.data());
                for (const auto &seg : zeroSegments(values, grid, grid, ax0, by0, ax1, by1))
                    canvas.line(seg[0], seg[1], seg[2], seg[3], style::manifold, 1.6);

                const std::size_t count = verdicts.size();
                for (std::size_t k = 0; k < count; ++k)
                {
                    const Eigen::VectorXd x = p.toConfiguration(p.points.data() + k * n);
                    if (inSlab(x.data()))
                        canvas.dot(x(slice.a), x(slice.b), 2.6, verdicts[k] ? style::pointColliding : style::pointFree);
                }
            }

            const double markerRadius = 0.012 * std::max(ax1 - ax0, by1 - by0);
            canvas.circle(s.start[slice.a], s.start[slice.b], markerRadius, style::start, {1, 1, 1, 1}, 1.5);
            canvas.circle(s.goal[slice.a], s.goal[slice.b], markerRadius, style::goal, {1, 1, 1, 1}, 1.5);
            canvas.unclip();
            canvas.frame({0.2, 0.2, 0.2, 1});
            const Panel &panel = canvas.panel();
            const auto corner = panel.toPage(ax0, by0);
            canvas.text(corner[0], corner[1] + 16, axisName(s, slice.a) + " (horizontal) vs " +
                                                       axisName(s, slice.b) + " (vertical)" +
                                                       (n == 3 ? ", " + axisName(s, 3 - slice.a - slice.b) +
                                                                     " at the goal's value" : ""),
                        12, style::text);
        }
    }  // namespace

    void renderConfigurationSpace(const PictureInput &in, const std::string &file)
    {
        const scene::Scene &s = *in.scene;
        const int n = s.dimension();
        std::vector<Slice> slices = n == 2 ? std::vector<Slice>{{0, 1}} : std::vector<Slice>{{0, 1}, {0, 2}, {1, 2}};
        const double width = std::max(minPageWidth, margin + slices.size() * (panelPixels + margin));
        const double height = 60 + panelPixels + 70;
        Canvas canvas(file, static_cast<int>(width), static_cast<int>(height));
        const std::vector<bool> verdicts = in.proof != nullptr ? proofVerdicts(s, *in.proof) : std::vector<bool>{};
        std::size_t colliding = 0;
        for (const bool v : verdicts)
            colliding += v ? 1 : 0;

        std::string title = s.name + ": configuration space";
        if (in.proof != nullptr)
            title += " - proof with " + std::to_string(verdicts.size()) + " surface points, " +
                     std::to_string(colliding) + " in collision";
        canvas.text(margin, 30, title, 16, style::text);
        for (std::size_t k = 0; k < slices.size(); ++k)
        {
            const Slice &sl = slices[k];
            const double used = slices.size() * (panelPixels + margin) - margin;
            canvas.setPanel(Panel{(width - used) / 2 + k * (panelPixels + margin), 50, panelPixels, panelPixels,
                                  s.robot.lower[sl.a], s.robot.upper[sl.a], s.robot.lower[sl.b], s.robot.upper[sl.b]});
            drawSlice(canvas, in, sl, verdicts);
        }
        std::vector<std::pair<Colour, std::string>> items{
            {style::obstacle, "in collision"}, {style::start, "start"}, {style::goal, "goal"}};
        if (in.roadmap != nullptr)
            items.push_back({style::roadmapVertex, "roadmap"});
        if (in.proof != nullptr)
        {
            items.push_back({style::manifold, "learned manifold M = 0"});
            items.push_back({style::pointColliding, "surface point, colliding"});
            items.push_back({style::pointFree, "surface point, free"});
        }
        style::legend(canvas, margin, height - 25, items);
        canvas.finish();
    }
}  // namespace ompl_infeas::render
