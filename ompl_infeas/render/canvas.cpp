#include "ompl_infeas/render/canvas.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>

#include <cairo-svg.h>
#include <cairo.h>

namespace ompl_infeas::render
{
    namespace
    {
        bool endsWith(const std::string &s, const std::string &tail)
        {
            return s.size() >= tail.size() && std::equal(tail.rbegin(), tail.rend(), s.rbegin(),
                                                         [](char a, char b) { return std::tolower(a) == b; });
        }
    }  // namespace

    std::array<double, 2> Panel::toPage(double x, double y) const
    {
        const double s = scale();
        const double usedW = (x1 - x0) * s, usedH = (y1 - y0) * s;
        return {left + (width - usedW) / 2 + (x - x0) * s, top + (height - usedH) / 2 + (y1 - y) * s};
    }

    double Panel::scale() const
    {
        return std::min(width / std::max(x1 - x0, 1e-12), height / std::max(y1 - y0, 1e-12));
    }

    struct Canvas::Impl
    {
        std::string file;
        bool png{false};
        cairo_surface_t *surface{nullptr};
        cairo_t *cr{nullptr};
        bool finished{false};

        void setColour(const Colour &c) const
        {
            cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
        }
    };

    Canvas::Canvas(const std::string &file, int width, int height) : impl_(std::make_unique<Impl>())
    {
        impl_->file = file;
        if (endsWith(file, ".png"))
        {
            impl_->png = true;
            impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
        }
        else if (endsWith(file, ".svg"))
            impl_->surface = cairo_svg_surface_create(file.c_str(), width, height);
        else
            throw RenderError(file + ": expected a file name ending in .svg or .png");
        if (cairo_surface_status(impl_->surface) != CAIRO_STATUS_SUCCESS)
        {
            const std::string why = cairo_status_to_string(cairo_surface_status(impl_->surface));
            cairo_surface_destroy(impl_->surface);
            throw RenderError(file + ": cannot create the picture (" + why + ")");
        }
        impl_->cr = cairo_create(impl_->surface);
        cairo_set_source_rgb(impl_->cr, 1, 1, 1);
        cairo_paint(impl_->cr);
        cairo_set_line_cap(impl_->cr, CAIRO_LINE_CAP_ROUND);
        cairo_set_line_join(impl_->cr, CAIRO_LINE_JOIN_ROUND);
    }

    Canvas::~Canvas()
    {
        if (impl_->cr != nullptr)
            cairo_destroy(impl_->cr);
        if (impl_->surface != nullptr)
            cairo_surface_destroy(impl_->surface);
    }

    void Canvas::setPanel(const Panel &panel)
    {
        panel_ = panel;
    }

    void Canvas::image(const std::vector<unsigned char> &rgba, int columns, int rows, double x0, double y0, double x1,
                       double y1)
    {
        cairo_surface_t *img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, columns, rows);
        cairo_surface_flush(img);
        unsigned char *data = cairo_image_surface_get_data(img);
        const int stride = cairo_image_surface_get_stride(img);
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < columns; ++c)
            {
                const unsigned char *p = rgba.data() + 4 * (static_cast<std::size_t>(r) * columns + c);
                // Cairo wants native-endian premultiplied ARGB in 32-bit words.
                const unsigned a = p[3];
                const std::uint32_t word = (a << 24) | ((p[0] * a / 255) << 16) | ((p[1] * a / 255) << 8) |
                                           (p[2] * a / 255);
                *reinterpret_cast<std::uint32_t *>(data + static_cast<std::size_t>(r) * stride + 4 * c) = word;
            }
        cairo_surface_mark_dirty(img);
        const auto topLeft = panel_.toPage(x0, y1), bottomRight = panel_.toPage(x1, y0);
        cairo_save(impl_->cr);
        cairo_translate(impl_->cr, topLeft[0], topLeft[1]);
        cairo_scale(impl_->cr, (bottomRight[0] - topLeft[0]) / columns, (bottomRight[1] - topLeft[1]) / rows);
        cairo_set_source_surface(impl_->cr, img, 0, 0);
        cairo_pattern_set_filter(cairo_get_source(impl_->cr), CAIRO_FILTER_NEAREST);
        cairo_paint(impl_->cr);
        cairo_restore(impl_->cr);
        cairo_surface_destroy(img);
    }

    void Canvas::line(double xa, double ya, double xb, double yb, const Colour &c, double pagePixels)
    {
        const auto a = panel_.toPage(xa, ya), b = panel_.toPage(xb, yb);
        cairo_move_to(impl_->cr, a[0], a[1]);
        cairo_line_to(impl_->cr, b[0], b[1]);
        impl_->setColour(c);
        cairo_set_line_width(impl_->cr, pagePixels);
        cairo_stroke(impl_->cr);
    }

    void Canvas::circle(double x, double y, double radius, const Colour &fill, const Colour &outline,
                        double outlinePixels)
    {
        const auto p = panel_.toPage(x, y);
        cairo_new_path(impl_->cr);
        cairo_arc(impl_->cr, p[0], p[1], radius * panel_.scale(), 0, 2 * M_PI);
        impl_->setColour(fill);
        if (outlinePixels > 0.0)
        {
            cairo_fill_preserve(impl_->cr);
            impl_->setColour(outline);
            cairo_set_line_width(impl_->cr, outlinePixels);
            cairo_stroke(impl_->cr);
        }
        else
            cairo_fill(impl_->cr);
    }

    void Canvas::dot(double x, double y, double pagePixels, const Colour &fill)
    {
        const auto p = panel_.toPage(x, y);
        pageDot(p[0], p[1], pagePixels, fill);
    }

    void Canvas::pageDot(double pageX, double pageY, double pagePixels, const Colour &fill)
    {
        cairo_new_path(impl_->cr);
        cairo_arc(impl_->cr, pageX, pageY, pagePixels / 2, 0, 2 * M_PI);
        impl_->setColour(fill);
        cairo_fill(impl_->cr);
    }

    void Canvas::polygon(const std::vector<std::array<double, 2>> &points, const Colour &fill, const Colour &outline,
                         double outlinePixels)
    {
        if (points.empty())
            return;
        cairo_new_path(impl_->cr);
        for (const auto &q : points)
        {
            const auto p = panel_.toPage(q[0], q[1]);
            cairo_line_to(impl_->cr, p[0], p[1]);
        }
        cairo_close_path(impl_->cr);
        impl_->setColour(fill);
        cairo_fill_preserve(impl_->cr);
        impl_->setColour(outline);
        cairo_set_line_width(impl_->cr, outlinePixels);
        cairo_stroke(impl_->cr);
    }

    void Canvas::text(double pageX, double pageY, const std::string &s, double size, const Colour &c)
    {
        cairo_select_font_face(impl_->cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(impl_->cr, size);
        impl_->setColour(c);
        cairo_move_to(impl_->cr, pageX, pageY);
        cairo_show_text(impl_->cr, s.c_str());
    }

    void Canvas::frame(const Colour &c)
    {
        const auto a = panel_.toPage(panel_.x0, panel_.y1), b = panel_.toPage(panel_.x1, panel_.y0);
        cairo_rectangle(impl_->cr, a[0], a[1], b[0] - a[0], b[1] - a[1]);
        impl_->setColour(c);
        cairo_set_line_width(impl_->cr, 1.0);
        cairo_stroke(impl_->cr);
    }

    void Canvas::clipToPanel()
    {
        const auto a = panel_.toPage(panel_.x0, panel_.y1), b = panel_.toPage(panel_.x1, panel_.y0);
        cairo_save(impl_->cr);
        cairo_new_path(impl_->cr);
        cairo_rectangle(impl_->cr, a[0], a[1], b[0] - a[0], b[1] - a[1]);
        cairo_clip(impl_->cr);
    }

    void Canvas::unclip()
    {
        cairo_restore(impl_->cr);
    }

    void Canvas::finish()
    {
        if (impl_->finished)
            return;
        impl_->finished = true;
        cairo_surface_flush(impl_->surface);
        cairo_status_t status = CAIRO_STATUS_SUCCESS;
        if (impl_->png)
            status = cairo_surface_write_to_png(impl_->surface, impl_->file.c_str());
        else
        {
            cairo_surface_finish(impl_->surface);
            status = cairo_surface_status(impl_->surface);
        }
        if (status != CAIRO_STATUS_SUCCESS)
            throw RenderError(impl_->file + ": cannot write the picture (" + cairo_status_to_string(status) + ")");
    }
}  // namespace ompl_infeas::render
