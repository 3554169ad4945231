// Pictures: the zero-set contour, the canvas's errors, and what the pictures show where
// (pixels read back from PNG files), and the viewer's data.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <cairo.h>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "ompl_infeas/proof/proof_file.h"
#include "ompl_infeas/render/canvas.h"
#include "ompl_infeas/render/picture.h"
#include "ompl_infeas/render/viewer_html.h"
#include "ompl_infeas/render/zero_set.h"
#include "temporary_file.h"

using namespace ompl_infeas;
using Catch::Matchers::ContainsSubstring;

namespace
{
    // RGB of the pixel at page (x, y) of a PNG file.
    struct Pixels
    {
        cairo_surface_t *surface;
        explicit Pixels(const std::string &file) : surface(cairo_image_surface_create_from_png(file.c_str()))
        {
            REQUIRE(cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS);
        }
        ~Pixels()
        {
            cairo_surface_destroy(surface);
        }
        std::array<int, 3> at(int x, int y) const
        {
            const unsigned char *row = cairo_image_surface_get_data(surface) +
                                       static_cast<std::size_t>(y) * cairo_image_surface_get_stride(surface);
            const std::uint32_t word = reinterpret_cast<const std::uint32_t *>(row)[x];
            return {static_cast<int>((word >> 16) & 255), static_cast<int>((word >> 8) & 255),
                    static_cast<int>(word & 255)};
        }
        int width() const
        {
            return cairo_image_surface_get_width(surface);
        }
    };

    bool near(const std::array<int, 3> &a, const render::Colour &c, int tolerance = 40)
    {
        return std::abs(a[0] - static_cast<int>(255 * c.r)) <= tolerance &&
               std::abs(a[1] - static_cast<int>(255 * c.g)) <= tolerance &&
               std::abs(a[2] - static_cast<int>(255 * c.b)) <= tolerance;
    }

    std::string temporary(const std::string &name)
    {
        return test_support::temporaryFile("render_" + name);
    }
}  // namespace

TEST_CASE("the zero set of a sampled circle lies on the circle", "[render]")
{
    const int cells = 64;
    std::vector<double> values((cells + 1) * (cells + 1));
    for (int r = 0; r <= cells; ++r)
        for (int c = 0; c <= cells; ++c)
        {
            const double x = -1.0 + 2.0 * c / cells, y = -1.0 + 2.0 * r / cells;
            values[r * (cells + 1) + c] = x * x + y * y - 0.36;
        }
    const auto segments = render::zeroSegments(values, cells, cells, -1, -1, 1, 1);
    REQUIRE(segments.size() > 50);
    double length = 0.0;
    for (const auto &s : segments)
    {
        for (int e = 0; e < 2; ++e)
            CHECK(std::abs(std::hypot(s[2 * e], s[2 * e + 1]) - 0.6) < 2.0 / cells * 0.1);
        length += std::hypot(s[2] - s[0], s[3] - s[1]);
    }
    CHECK(std::abs(length - 2 * M_PI * 0.6) < 0.02);
    // No sign change, no segment.
    std::vector<double> positive(values.size(), 1.0);
    CHECK(render::zeroSegments(positive, cells, cells, -1, -1, 1, 1).empty());
}

TEST_CASE("pictures name the file and the reason when they cannot be written", "[render]")
{
    CHECK_THROWS_WITH(render::Canvas("picture.jpeg", 10, 10), ContainsSubstring("picture.jpeg: expected a file name ending in .svg or .png"));
    render::Canvas png("/nonexistent-directory/x.png", 10, 10);
    CHECK_THROWS_WITH(png.finish(), ContainsSubstring("/nonexistent-directory/x.png: cannot write"));
    CHECK_THROWS_WITH(render::Canvas("/nonexistent-directory/x.svg", 10, 10),
                      ContainsSubstring("/nonexistent-directory/x.svg: cannot create"));
    const scene::Scene ur5 = scene::loadScene(OMPL_INFEAS_SCENE_DIR "/ur5_6dof_cup.yaml");
    render::PictureInput input;
    input.scene = &ur5;
    CHECK_THROWS_WITH(render::renderPicture(input, temporary("ur5.svg"), render::View::ConfigurationSpace),
                      ContainsSubstring("needs 2 or 3 DoF; ur5_6dof_cup has 6"));
    render::View view;
    CHECK_FALSE(render::parseView("sideways", view));
    CHECK(render::parseView("workspace", view));
    CHECK(view == render::View::Workspace);
}

TEST_CASE("the configuration-space picture shows obstacles, start, goal and the proof where they are", "[render]")
{
    const scene::Scene s = scene::loadScene(OMPL_INFEAS_SCENE_DIR "/point2d_enclosed_goal.yaml");
    render::PictureInput input;
    input.scene = &s;
    const std::string file = temporary("point2d.png");
    render::renderPicture(input, file);
    const Pixels image(file);
    // The panel is 520 px square and centred on a 1000 px page from y = 50; the scene's bounds
    // are [-1, 1]^2 (see point2d.urdf), so world (x, y) is page (500 - 260 + (x + 1) 260, ...).
    REQUIRE(image.width() == 1000);
    REQUIRE(s.robot.lower[0] == -1.0);
    REQUIRE(s.robot.upper[1] == 1.0);
    auto page = [](double x, double y) {
        return std::array<int, 2>{static_cast<int>(240 + (x + 1) * 260), static_cast<int>(50 + (1 - y) * 260)};
    };
    const auto wall = page(0.4, 0.175), free = page(-0.2, 0.8), start = page(s.start[0], s.start[1]),
               goal = page(s.goal[0], s.goal[1]);
    CHECK(near(image.at(wall[0], wall[1]), {0.45, 0.47, 0.50}, 10));
    CHECK(near(image.at(free[0], free[1]), {1, 1, 1}, 10));
    CHECK(near(image.at(start[0], start[1]), {0.10, 0.30, 0.90}));
    CHECK(near(image.at(goal[0], goal[1]), {0.95, 0.60, 0.05}));

    // With a proof: its points are drawn red (in collision) on the walls.
    const proof::InfeasibilityProof p = proof::loadProof(OMPL_INFEAS_TEST_PROOF);
    input.proof = &p;
    const std::vector<bool> verdicts = render::proofVerdicts(s, p);
    REQUIRE(verdicts.size() == p.edges.size());
    for (const bool v : verdicts)
        CHECK(v);
    render::renderPicture(input, file);
    const Pixels withProof(file);
    int red = 0;
    for (std::size_t k = 0; k < verdicts.size(); ++k)
    {
        const Eigen::VectorXd q = p.toConfiguration(p.points.data() + 2 * k);
        const auto at = page(q(0), q(1));
        red += near(withProof.at(at[0], at[1]), {0.85, 0.15, 0.10}, 60) ? 1 : 0;
    }
    CHECK(red > static_cast<int>(verdicts.size() * 3 / 4));
    // An SVG of the same.
    const std::string svg = temporary("point2d.svg");
    render::renderPicture(input, svg);
    std::ifstream in(svg);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK_THAT(text, ContainsSubstring("<svg"));
    CHECK(text.size() > 10000);
}

TEST_CASE("the workspace picture and the viewer's data describe the robot scene", "[render]")
{
    const scene::Scene s = scene::loadScene(OMPL_INFEAS_SCENE_DIR "/ur5_6dof_cup.yaml");
    render::PictureInput input;
    input.scene = &s;
    const std::string file = temporary("ur5.png");
    render::renderPicture(input, file);
    const Pixels image(file);
    CHECK(image.width() == 1420);
    const std::string json = render::viewerJson(input);
    CHECK_THAT(json, ContainsSubstring("\"name\":\"ur5_6dof_cup\""));
    CHECK_THAT(json, ContainsSubstring("\"label\":\"start\""));
    CHECK_THAT(json, ContainsSubstring("\"label\":\"goal\""));
    CHECK_THAT(json, ContainsSubstring("\"type\":\"box\""));
    CHECK(json.find('<') == std::string::npos);
    // A missing three.js is an error that says where to get it, and leaves no page behind.
    const std::string page = temporary("ur5.html");
    std::filesystem::remove(page);
    CHECK_THROWS_WITH(render::writeViewer(input, "/nonexistent/three.min.js", page),
                      ContainsSubstring("/nonexistent/three.min.js: cannot read three.js"));
    CHECK_FALSE(std::filesystem::exists(page));
}
