#ifndef OMPL_INFEAS_RENDER_CANVAS_H
#define OMPL_INFEAS_RENDER_CANVAS_H

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_infeas::render
{
    /// \brief A picture that cannot be written: the message names the file and why.
    class RenderError : public std::runtime_error
    {
    public:
        explicit RenderError(const std::string &what) : std::runtime_error(what)
        {
        }
    };

    /// \brief Red, green, blue and opacity in [0, 1].
    struct Colour
    {
        double r, g, b, a{1.0};
    };

    /// \brief A rectangle of the page (pixels, y down) showing a rectangle of the world
    /// [x0, x1] x [y0, y1] (y up), with equal scale on both axes (the world rectangle is
    /// centred in the panel).
    struct Panel
    {
        double left, top, width, height;
        double x0, x1, y0, y1;

        std::array<double, 2> toPage(double x, double y) const;
        /// \brief World length to page length.
        double scale() const;
    };

    /// \brief A page drawn with Cairo into an SVG or PNG file (chosen by the file's extension),
    /// in world coordinates of a panel. Written on finish() or destruction.
    class Canvas
    {
    public:
        /// \brief Throws RenderError when the extension is neither .svg nor .png or the file
        /// cannot be created.
        Canvas(const std::string &file, int width, int height);
        ~Canvas();
        Canvas(const Canvas &) = delete;
        Canvas &operator=(const Canvas &) = delete;

        void setPanel(const Panel &panel);
        const Panel &panel() const
        {
            return panel_;
        }

        /// \brief An RGBA raster (row-major, top row first, 4 bytes per pixel) stretched over
        /// the world rectangle [x0, x1] x [y0, y1] of the current panel.
        void image(const std::vector<unsigned char> &rgba, int columns, int rows, double x0, double y0, double x1,
                   double y1);
        void line(double xa, double ya, double xb, double yb, const Colour &c, double pagePixels);
        /// \brief World-radius circle; outline width in page pixels (0: none).
        void circle(double x, double y, double radius, const Colour &fill, const Colour &outline = {0, 0, 0, 0},
                    double outlinePixels = 0.0);
        /// \brief A dot of a fixed page size, whatever the world scale.
        void dot(double x, double y, double pagePixels, const Colour &fill);
        void polygon(const std::vector<std::array<double, 2>> &points, const Colour &fill, const Colour &outline,
                     double outlinePixels);
        /// \brief A dot at page coordinates (pixels), for legends.
        void pageDot(double pageX, double pageY, double pagePixels, const Colour &fill);
        /// \brief Page coordinates (pixels), not world ones: titles and legends.
        void text(double pageX, double pageY, const std::string &s, double size, const Colour &c = {0, 0, 0, 1});
        void frame(const Colour &c);
        /// \brief Until unclip(), drawing stays inside the current panel's world rectangle.
        void clipToPanel();
        void unclip();

        /// \brief Writes the file; throws RenderError naming it on failure.
        void finish();

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
        Panel panel_{};
    };
}  // namespace ompl_infeas::render

#endif
