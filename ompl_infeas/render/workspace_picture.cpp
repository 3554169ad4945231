// The workspace picture of a robot scene (see picture.h): top, front and side orthographic views.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "ompl_infeas/render/canvas.h"
#include "ompl_infeas/render/picture.h"
#include "ompl_infeas/render/picture_style.h"
#include "ompl_infeas/scene/kinematic_chain.h"

namespace ompl_infeas::render
{
    namespace
    {
        constexpr double panelPixels = 420;
        constexpr double margin = 40;
        constexpr std::size_t ghostCount = 6;

        using Point3 = std::array<double, 3>;
        using Point2 = std::array<double, 2>;

        // Andrew's monotone chain; the hull of a projected obstacle is its silhouette.
        std::vector<Point2> convexHull(std::vector<Point2> p)
        {
            std::sort(p.begin(), p.end());
            p.erase(std::unique(p.begin(), p.end()), p.end());
            if (p.size() < 3)
                return p;
            auto cross = [](const Point2 &o, const Point2 &a, const Point2 &b) {
                return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
            };
            std::vector<Point2> h(2 * p.size());
            std::size_t k = 0;
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0)
                    --k;
                h[k++] = p[i];
            }
            for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i)
            {
                while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0)
                    --k;
                h[k++] = p[i - 1];
            }
            h.resize(k - 1);
            return h;
        }

        // Surface samples of an obstacle in the world: box corners, cylinder rims, or (for a
        // sphere) nothing: spheres are drawn as circles.
        std::vector<Point3> obstacleOutlinePoints(const scene::Obstacle<double> &o)
        {
            std::vector<Point3> local;
            if (o.type == scene::kBox)
            {
                for (int c = 0; c < 8; ++c)
                    local.push_back({(c & 1 ? 1 : -1) * o.size[0], (c & 2 ? 1 : -1) * o.size[1],
                                     (c & 4 ? 1 : -1) * o.size[2]});
            }
            else if (o.type == scene::kCylinder)
            {
                for (int k = 0; k < 48; ++k)
                {
                    const double t = 2 * M_PI * k / 48;
                    for (const double z : {-o.size[1], o.size[1]})
                        local.push_back({o.size[0] * std::cos(t), o.size[0] * std::sin(t), z});
                }
            }
            std::vector<Point3> world(local.size());
            for (std::size_t k = 0; k < local.size(); ++k)
                scene::transformPoint(o.pose, local[k].data(), world[k].data());
            return world;
        }

        // Sphere centres (world) and radii of the robot at q.
        std::vector<std::array<double, 4>> robotSpheres(const scene::Scene &s, const double *q)
        {
            const auto view = s.view();
            scene::RigidTransform<double> poses[scene::kMaxLinks];
            scene::forwardKinematics(view, q, poses);
            std::vector<std::array<double, 4>> out(static_cast<std::size_t>(view.sphereCount));
            for (int k = 0; k < view.sphereCount; ++k)
            {
                scene::sphereCentre(view, poses, k, out[k].data());
                out[k][3] = view.spheres[k].radius;
            }
            return out;
        }

        struct ViewAxes
        {
            int h, v;
            const char *name;
        };
    }  // namespace

    void renderWorkspace(const PictureInput &in, const std::string &file)
    {
        const scene::Scene &s = *in.scene;
        const int n = s.dimension();
        const auto startSpheres = robotSpheres(s, s.start.data());
        const auto goalSpheres = robotSpheres(s, s.goal.data());
        std::vector<std::vector<std::array<double, 4>>> ghosts;
        std::vector<bool> verdicts;
        if (in.proof != nullptr)
        {
            verdicts = proofVerdicts(s, *in.proof);
            const std::size_t count = verdicts.size();
            const std::size_t shown = std::min(ghostCount, count);
            for (std::size_t g = 0; g < shown; ++g)
            {
                const std::size_t k = g * count / shown;
                const Eigen::VectorXd q = in.proof->toConfiguration(in.proof->points.data() + k * n);
                ghosts.push_back(robotSpheres(s, q.data()));
            }
        }

        // World bounds: the obstacles' bounding balls and the drawn robot spheres.
        Point3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
        Point3 hi{-lo[0], -lo[1], -lo[2]};
        auto grow = [&](const double *c, double r) {
            for (int i = 0; i < 3; ++i)
            {
                lo[i] = std::min(lo[i], c[i] - r);
                hi[i] = std::max(hi[i], c[i] + r);
            }
        };
        for (const auto &o : s.obstacles)
            grow(o.pose.t, o.bound);
        for (const auto *set : {&startSpheres, &goalSpheres})
            for (const auto &sp : *set)
                grow(sp.data(), sp[3]);
        for (const auto &g : ghosts)
            for (const auto &sp : g)
                grow(sp.data(), sp[3]);
        for (int i = 0; i < 3; ++i)
        {
            const double pad = 0.05 * (hi[i] - lo[i]) + 1e-3;
            lo[i] -= pad;
            hi[i] += pad;
        }

        const ViewAxes views[3] = {{0, 1, "top (x right, y up)"}, {0, 2, "front (x right, z up)"},
                                   {1, 2, "side (y right, z up)"}};
        const double width = margin + 3 * (panelPixels + margin), height = 60 + panelPixels + 70;
        Canvas canvas(file, static_cast<int>(width), static_cast<int>(height));
        std::string title = s.name + ": workspace";
        if (in.proof != nullptr)
        {
            const auto colliding = static_cast<std::size_t>(std::count(verdicts.begin(), verdicts.end(), true));
            title += " - proof with " + std::to_string(verdicts.size()) + " surface points, " +
                     std::to_string(colliding) + " in collision; " + std::to_string(ghosts.size()) +
                     " of them drawn as ghost arms";
        }
        canvas.text(margin, 30, title, 16, style::text);

        for (int vi = 0; vi < 3; ++vi)
        {
            const ViewAxes &va = views[vi];
            canvas.setPanel(Panel{margin + vi * (panelPixels + margin), 50, panelPixels, panelPixels, lo[va.h], hi[va.h],
                                  lo[va.v], hi[va.v]});
            canvas.clipToPanel();
            for (const auto &o : s.obstacles)
            {
                if (o.type == scene::kSphere)
                {
                    canvas.circle(o.pose.t[va.h], o.pose.t[va.v], o.size[0], {style::obstacle.r, style::obstacle.g,
                                                                               style::obstacle.b, 0.5},
                                  style::obstacleOutline, 1.0);
                    continue;
                }
                std::vector<Point2> projected;
                for (const Point3 &p : obstacleOutlinePoints(o))
                    projected.push_back({p[va.h], p[va.v]});
                canvas.polygon(convexHull(projected), {style::obstacle.r, style::obstacle.g, style::obstacle.b, 0.5},
                               style::obstacleOutline, 1.0);
            }
            for (std::size_t g = 0; g < ghosts.size(); ++g)
                for (const auto &sp : ghosts[g])
                    canvas.circle(sp[va.h], sp[va.v], sp[3], style::ghost,
                                  verdicts.empty() ? style::ghost : Colour{0.85, 0.15, 0.10, 0.25}, 0.6);
            for (const auto &sp : startSpheres)
                canvas.circle(sp[va.h], sp[va.v], sp[3], {style::start.r, style::start.g, style::start.b, 0.35},
                              style::start, 0.8);
            for (const auto &sp : goalSpheres)
                canvas.circle(sp[va.h], sp[va.v], sp[3], {style::goal.r, style::goal.g, style::goal.b, 0.35},
                              style::goal, 0.8);
            canvas.unclip();
            canvas.frame({0.2, 0.2, 0.2, 1});
            const auto corner = canvas.panel().toPage(lo[va.h], lo[va.v]);
            canvas.text(corner[0], corner[1] + 16, va.name, 12, style::text);
        }
        std::vector<std::pair<Colour, std::string>> items{
            {style::obstacle, "obstacle"}, {style::start, "robot at start"}, {style::goal, "robot at goal"}};
        if (!ghosts.empty())
            items.push_back({Colour{0.6, 0.4, 0.4, 1.0}, "robot at proof points (ghosts)"});
        style::legend(canvas, margin, height - 25, items);
        canvas.finish();
    }
}  // namespace ompl_infeas::render
