#pragma once
// Private to sensorplan_viz: a cairo drawing target (PNG image surface or SVG surface) with the
// few primitives the plots and pictures need. cairo stays out of the public headers.
#include <cairo.h>

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sensorplan/viz/Image.h"

namespace sensorplan::viz {

enum class HAlign { Left, Center, Right };
enum class VAlign { Top, Middle, Bottom };
enum class Stroke { Solid, Dashed };
enum class Fill { Filled, Hollow };
enum class Weight { Normal, Bold };

class Canvas {
  public:
    /// @throws InputError naming @p path for an extension other than .png / .svg.
    Canvas(const std::string& path, int width, int height);
    ~Canvas();
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;

    cairo_t* cr() { return cr_; }
    int width() const { return width_; }
    int height() const { return height_; }

    void setColor(const Color& c);
    void fillBackground(const Color& c);
    void line(double x0, double y0, double x1, double y1, double width, const Color& c, Stroke stroke = Stroke::Solid);
    void rect(double x, double y, double w, double h, const Color& fill);
    void rectOutline(double x, double y, double w, double h, double lineWidth, const Color& c);
    void circle(double x, double y, double r, const Color& c, Fill fill = Fill::Filled);
    /// An arrowhead at (x, y) pointing along (dx, dy).
    void arrowHead(double x, double y, double dx, double dy, double size, const Color& c);
    /// Shades the inside of the closed polylines made of @p edges (picture coordinates, px) by the
    /// even-odd rule, one pixel row at a time between rows @p top and @p bottom. Works on edge soups
    /// (a sliced mesh's pieces need not be chained into loops).
    void fillEvenOdd(const std::vector<std::array<Eigen::Vector2d, 2>>& edges, double top, double bottom,
                     const Color& c);
    /// Draws @p text anchored at (x, y); @p angle in rad (counter-clockwise on screen = negative).
    void text(double x, double y, const std::string& text, double size, const Color& c, HAlign h = HAlign::Left,
              VAlign v = VAlign::Bottom, Weight weight = Weight::Normal, double angle = 0.0);
    double textWidth(const std::string& text, double size, Weight weight = Weight::Normal);
    /// Width of @p text without a canvas (to size a picture before drawing it).
    static double measureText(const std::string& text, double size, Weight weight = Weight::Normal);

    /// Writes the file, PNG or SVG, by writeFileAtomically (sensorplan/core/AtomicFile.h): whole or
    /// not at all, through a fresh temporary beside it; nothing is on disk before.
    /// @throws InputError naming the path when it cannot be written.
    void finish();

  private:
    std::string path_;
    std::string bytes_;  // the SVG as cairo writes it, or the PNG at finish(): written whole by finish()
    ImageFormat format_;
    int width_, height_;
    cairo_surface_t* surface_ = nullptr;
    cairo_t* cr_ = nullptr;
    bool finished_ = false;
};

}  // namespace sensorplan::viz
