#pragma once
/// @file A small plotting layer on cairo: axes, ticks, labels, legend, scatter, lines, bars.
#include <optional>
#include <string>
#include <vector>

#include "sensorplan/viz/Image.h"

namespace sensorplan::viz {

enum class SeriesKind {
    Scatter,  ///< one dot per (x, y)
    Line,     ///< a polyline through the points in order, with a marker at each
    Bars,     ///< bars at categories x = 0, 1, ...; several bar series are grouped side by side
};

struct Series {
    std::string label;  ///< legend text; empty = not in the legend
    SeriesKind kind = SeriesKind::Scatter;
    std::vector<double> x;
    std::vector<double> y;
    Color color{0.12, 0.38, 0.70, 1.0};
    double markerSize = 2.5;  ///< px (radius)
    bool hollow = false;      ///< draw markers as rings (e.g. reference values)
    bool dashed = false;      ///< Line only
};

/// Where the legend box goes inside the plot area.
enum class LegendPosition { TopLeft, TopRight, BottomRight };

/// One plot. Axis ranges come from the data unless given; ticks are chosen at 1, 2, 5 x 10^k.
struct PlotSpec {
    std::string title;
    std::string subtitle;  ///< a smaller second line under the title (setup, trial count)
    std::string xLabel;
    std::string yLabel;
    std::vector<Series> series;
    /// Draw y = x and use the same range on both axes (per-problem scatter of two algorithms).
    bool diagonal = false;
    /// Horizontal reference lines (e.g. y = 0 for differences).
    std::vector<double> horizontalLines;
    /// Category names for bar plots, one per x = 0, 1, ... (ticks of the x axis).
    std::vector<std::string> xCategories;
    std::optional<double> xMin, xMax, yMin, yMax;
    LegendPosition legend = LegendPosition::TopLeft;
    int width = 720;   ///< px (pt for SVG)
    int height = 540;  ///< px (pt for SVG)
};

/// Draws @p plot into @p path, PNG or SVG by the extension.
/// @throws sensorplan::InputError naming the path for another extension or when it cannot be written.
void drawPlot(const PlotSpec& plot, const std::string& path);

/// "Nice" tick positions covering [lo, hi] (about @p target ticks at 1, 2 or 5 x 10^k).
std::vector<double> niceTicks(double lo, double hi, int target = 6);

}  // namespace sensorplan::viz
