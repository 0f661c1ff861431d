#include "Canvas.h"

#include <cairo-svg.h>

#include <algorithm>
#include <cmath>

#include "sensorplan/core/AtomicFile.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"

namespace sensorplan::viz {

ImageFormat imageFormatOf(const std::string& path) {
    const auto dot = path.find_last_of('.');
    const std::string ext = toLower(dot == std::string::npos ? "" : path.substr(dot));
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".svg") return ImageFormat::Svg;
    throw InputError("picture \"" + path + "\": unknown image format \"" + ext +
                     "\"; the file name must end in .png or .svg");
}

namespace {

/// cairo's write callback: appends to the std::string @p closure.
cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

}  // namespace

Canvas::Canvas(const std::string& path, int width, int height)
    : path_(path), format_(imageFormatOf(path)), width_(width), height_(height) {
    surface_ = format_ == ImageFormat::Png ? cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height)
                                           : cairo_svg_surface_create_for_stream(appendBytes, &bytes_, width, height);
    cr_ = cairo_create(surface_);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
}

Canvas::~Canvas() {
    if (cr_) cairo_destroy(cr_);
    if (surface_) {
        if (!finished_) cairo_surface_finish(surface_);
        cairo_surface_destroy(surface_);
    }
}

void Canvas::setColor(const Color& c) {
    cairo_set_source_rgba(cr_, c.r, c.g, c.b, c.a);
}

void Canvas::fillBackground(const Color& c) {
    rect(0, 0, width_, height_, c);
}

void Canvas::line(double x0, double y0, double x1, double y1, double width, const Color& c, Stroke stroke) {
    const bool dashed = stroke == Stroke::Dashed;
    setColor(c);
    cairo_set_line_width(cr_, width);
    if (dashed) {
        const double dash[] = {5.0, 4.0};
        cairo_set_dash(cr_, dash, 2, 0.0);
    }
    cairo_move_to(cr_, x0, y0);
    cairo_line_to(cr_, x1, y1);
    cairo_stroke(cr_);
    if (dashed) cairo_set_dash(cr_, nullptr, 0, 0.0);
}

void Canvas::rect(double x, double y, double w, double h, const Color& fill) {
    setColor(fill);
    cairo_rectangle(cr_, x, y, w, h);
    cairo_fill(cr_);
}

void Canvas::rectOutline(double x, double y, double w, double h, double lineWidth, const Color& c) {
    setColor(c);
    cairo_set_line_width(cr_, lineWidth);
    cairo_rectangle(cr_, x, y, w, h);
    cairo_stroke(cr_);
}

void Canvas::fillEvenOdd(const std::vector<std::array<Eigen::Vector2d, 2>>& edges, double top, double bottom,
                         const Color& c) {
    std::vector<double> xs;
    for (double y = std::floor(top) + 0.5; y < bottom; y += 1.0) {
        xs.clear();
        for (const auto& e : edges) {
            const Eigen::Vector2d& a = e[0];
            const Eigen::Vector2d& b = e[1];
            if ((a.y() <= y) == (b.y() <= y)) continue;
            xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
        }
        std::sort(xs.begin(), xs.end());
        for (std::size_t i = 0; i + 1 < xs.size(); i += 2)
            if (xs[i + 1] > xs[i]) rect(xs[i], y - 0.5, xs[i + 1] - xs[i], 1.0, c);
    }
}

void Canvas::circle(double x, double y, double r, const Color& c, Fill fill) {
    const bool hollow = fill == Fill::Hollow;
    setColor(c);
    cairo_new_sub_path(cr_);
    cairo_arc(cr_, x, y, r, 0.0, 6.283185307179586);
    if (hollow) {
        cairo_set_line_width(cr_, std::max(1.0, r / 2.5));
        cairo_stroke(cr_);
    } else {
        cairo_fill(cr_);
    }
}

void Canvas::arrowHead(double x, double y, double dx, double dy, double size, const Color& c) {
    const double len = std::hypot(dx, dy);
    if (len <= 0.0) return;
    const double ux = dx / len, uy = dy / len;
    setColor(c);
    cairo_move_to(cr_, x + ux * size * 0.6, y + uy * size * 0.6);
    cairo_line_to(cr_, x - ux * size * 0.6 - uy * size * 0.45, y - uy * size * 0.6 + ux * size * 0.45);
    cairo_line_to(cr_, x - ux * size * 0.6 + uy * size * 0.45, y - uy * size * 0.6 - ux * size * 0.45);
    cairo_close_path(cr_);
    cairo_fill(cr_);
}

namespace {
void selectFont(cairo_t* cr, double size, Weight weight) {
    const bool bold = weight == Weight::Bold;
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
}
}  // namespace

double Canvas::textWidth(const std::string& text, double size, Weight weight) {
    selectFont(cr_, size, weight);
    cairo_text_extents_t ext;
    cairo_text_extents(cr_, text.c_str(), &ext);
    return ext.x_advance;
}

double Canvas::measureText(const std::string& text, double size, Weight weight) {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t* cr = cairo_create(surface);
    selectFont(cr, size, weight);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, text.c_str(), &ext);
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    return ext.x_advance;
}

void Canvas::text(double x, double y, const std::string& text, double size, const Color& c, HAlign h, VAlign v,
                  Weight weight, double angle) {
    selectFont(cr_, size, weight);
    cairo_text_extents_t ext;
    cairo_text_extents(cr_, text.c_str(), &ext);
    cairo_font_extents_t font;
    cairo_font_extents(cr_, &font);
    double ox = 0.0, oy = 0.0;
    if (h == HAlign::Center) ox = -ext.x_advance / 2.0;
    if (h == HAlign::Right) ox = -ext.x_advance;
    if (v == VAlign::Top) oy = font.ascent;
    if (v == VAlign::Middle) oy = (font.ascent - font.descent) / 2.0;
    cairo_save(cr_);
    cairo_translate(cr_, x, y);
    cairo_rotate(cr_, angle);
    setColor(c);
    cairo_move_to(cr_, ox, oy);
    cairo_show_text(cr_, text.c_str());
    cairo_restore(cr_);
}

void Canvas::finish() {
    cairo_surface_flush(surface_);
    cairo_status_t status = cairo_status(cr_);
    if (status == CAIRO_STATUS_SUCCESS) {
        if (format_ == ImageFormat::Png) {
            status = cairo_surface_write_to_png_stream(surface_, appendBytes, &bytes_);
            cairo_surface_finish(surface_);
        } else {
            cairo_surface_finish(surface_);
            status = cairo_surface_status(surface_);
        }
    }
    finished_ = true;
    const std::string label = "picture \"" + path_ + "\": cannot write the file";
    if (status != CAIRO_STATUS_SUCCESS) throw InputError(label + " (" + cairo_status_to_string(status) + ")");
    writeFileAtomically(label, path_, bytes_);
    std::string().swap(bytes_);
}

}  // namespace sensorplan::viz
