#include "sensorplan/viz/Plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "Canvas.h"

namespace sensorplan::viz {

std::vector<double> niceTicks(double lo, double hi, int target) {
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
    const double raw = (hi - lo) / std::max(1, target);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * magnitude >= raw) {
            step = m * magnitude;
            break;
        }
    std::vector<double> ticks;
    for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step)
        ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
    return ticks;
}

namespace {

const Color kAxis{0.15, 0.15, 0.15, 1.0};
const Color kGrid{0.88, 0.88, 0.88, 1.0};
const Color kText{0.1, 0.1, 0.1, 1.0};

std::string tickLabel(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        if (!std::isfinite(v)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    /// Widens the range to take in 0 (bar charts start at zero).
    void includeZero() {
        if (!(lo <= hi)) lo = 0.0, hi = 1.0;
        lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
    }
    void finish() {
        if (!(lo <= hi)) lo = 0.0, hi = 1.0;
        if (hi - lo < 1e-12) {
            const double pad = std::max(1.0, std::abs(hi) * 0.1);
            lo -= pad;
            hi += pad;
        }
    }
};

/// Where the data goes: the value ranges and the plot area, and the maps between them.
struct Frame {
    Range xr, yr;
    bool categorical = false;
    std::size_t barSeries = 0;  ///< bar series share each category slot
    double left = 72, right = 24, top = 44, bottom = 58;
    double pw = 0, ph = 0;
    double sx(double x) const { return left + (x - xr.lo) / (xr.hi - xr.lo) * pw; }
    double sy(double y) const { return top + ph - (y - yr.lo) / (yr.hi - yr.lo) * ph; }
};

Frame frameOf(const PlotSpec& plot) {
    Frame f;
    for (const Series& s : plot.series)
        if (s.kind == SeriesKind::Bars) ++f.barSeries;
    Range& xr = f.xr;
    Range& yr = f.yr;
    for (const Series& s : plot.series) {
        for (double v : s.x) xr.add(v);
        for (double v : s.y) yr.add(v);
    }
    for (double h : plot.horizontalLines) yr.add(h);
    f.categorical = f.barSeries > 0 || !plot.xCategories.empty();
    if (f.categorical) {
        const double n = std::max<double>(plot.xCategories.size(), xr.hi >= xr.lo ? xr.hi + 1 : 1);
        xr.lo = -0.5;
        xr.hi = n - 0.5;
    }
    xr.finish();
    if (f.barSeries > 0) yr.includeZero();
    yr.finish();
    if (plot.diagonal) {
        const double lo = std::min({xr.lo, yr.lo, 0.0}), hi = std::max(xr.hi, yr.hi);
        xr.lo = yr.lo = lo;
        xr.hi = yr.hi = hi;
    }
    if (!f.categorical) {  // a little air around the data
        const double px = (xr.hi - xr.lo) * 0.03, py = (yr.hi - yr.lo) * 0.03;
        if (!plot.diagonal) xr.lo -= px;
        xr.hi += px;
        if (!plot.diagonal && !(f.barSeries > 0)) yr.lo -= py;
        yr.hi += py;
    } else {
        const double pad = (yr.hi - yr.lo) * 0.05;
        yr.hi += pad;
        if (yr.lo < 0) yr.lo -= pad;
    }
    if (plot.xMin) xr.lo = *plot.xMin;
    if (plot.xMax) xr.hi = *plot.xMax;
    if (plot.yMin) yr.lo = *plot.yMin;
    if (plot.yMax) yr.hi = *plot.yMax;
    f.top = plot.subtitle.empty() ? 44 : 62;
    f.pw = plot.width - f.left - f.right;
    f.ph = plot.height - f.top - f.bottom;
    return f;
}

/// Grid lines, reference lines and the y = x diagonal (clipped to the plot area by the caller).
void drawGridLines(Canvas& canvas, const PlotSpec& plot, const Frame& f) {
    for (double t : niceTicks(f.yr.lo, f.yr.hi)) canvas.line(f.left, f.sy(t), f.left + f.pw, f.sy(t), 1.0, kGrid);
    if (!f.categorical)
        for (double t : niceTicks(f.xr.lo, f.xr.hi)) canvas.line(f.sx(t), f.top, f.sx(t), f.top + f.ph, 1.0, kGrid);
    for (double h : plot.horizontalLines)
        canvas.line(f.left, f.sy(h), f.left + f.pw, f.sy(h), 1.2, {0.35, 0.35, 0.35, 1});
    if (plot.diagonal) {
        const double lo = std::max(f.xr.lo, f.yr.lo), hi = std::min(f.xr.hi, f.yr.hi);
        canvas.line(f.sx(lo), f.sy(lo), f.sx(hi), f.sy(hi), 1.4, {0.2, 0.2, 0.2, 0.9}, Stroke::Dashed);
    }
}

void drawMarkers(Canvas& canvas, const Series& s, const Frame& f) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
            canvas.circle(f.sx(s.x[i]), f.sy(s.y[i]), s.markerSize, s.color, s.hollow ? Fill::Hollow : Fill::Filled);
}

/// A polyline through the finite points (a gap where a value is not finite), then its markers.
void drawLine(Canvas& canvas, const Series& s, const Frame& f) {
    cairo_t* cr = canvas.cr();
    canvas.setColor(s.color);
    cairo_set_line_width(cr, 2.0);
    if (s.dashed) {
        const double dash[] = {6.0, 4.0};
        cairo_set_dash(cr, dash, 2, 0.0);
    }
    bool open = false;
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
            open = false;
            continue;
        }
        if (open)
            cairo_line_to(cr, f.sx(s.x[i]), f.sy(s.y[i]));
        else
            cairo_move_to(cr, f.sx(s.x[i]), f.sy(s.y[i]));
        open = true;
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    drawMarkers(canvas, s, f);
}

/// The @p barIndex-th bar series, in its share of each category slot.
void drawBars(Canvas& canvas, const Series& s, const Frame& f, std::size_t barIndex) {
    const double slot = 0.8 / std::max<std::size_t>(1, f.barSeries);
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.y[i])) continue;
        const double x0 = s.x[i] - 0.4 + slot * static_cast<double>(barIndex);
        const double base = std::clamp(0.0, f.yr.lo, f.yr.hi);
        const double y0 = f.sy(std::max(base, s.y[i])), y1 = f.sy(std::min(base, s.y[i]));
        canvas.rect(f.sx(x0) + 1, y0, f.sx(x0 + slot) - f.sx(x0) - 2, y1 - y0, s.color);
    }
}

void drawAxes(Canvas& canvas, const PlotSpec& plot, const Frame& f) {
    const double bottomY = f.top + f.ph;
    canvas.rectOutline(f.left, f.top, f.pw, f.ph, 1.2, kAxis);
    for (double t : niceTicks(f.yr.lo, f.yr.hi)) {
        canvas.line(f.left - 5, f.sy(t), f.left, f.sy(t), 1.2, kAxis);
        canvas.text(f.left - 8, f.sy(t), tickLabel(t), 11, kText, HAlign::Right, VAlign::Middle);
    }
    if (f.categorical) {
        for (std::size_t i = 0; i < plot.xCategories.size(); ++i) {
            const double x = f.sx(static_cast<double>(i));
            canvas.line(x, bottomY, x, bottomY + 5, 1.2, kAxis);
            canvas.text(x, bottomY + 8, plot.xCategories[i], 11, kText, HAlign::Center, VAlign::Top);
        }
    } else {
        for (double t : niceTicks(f.xr.lo, f.xr.hi)) {
            canvas.line(f.sx(t), bottomY, f.sx(t), bottomY + 5, 1.2, kAxis);
            canvas.text(f.sx(t), bottomY + 8, tickLabel(t), 11, kText, HAlign::Center, VAlign::Top);
        }
    }
    canvas.text(f.left + f.pw / 2.0, plot.height - 8, plot.xLabel, 13, kText, HAlign::Center, VAlign::Bottom);
    canvas.text(16, f.top + f.ph / 2.0, plot.yLabel, 13, kText, HAlign::Center, VAlign::Top, Weight::Normal,
                -1.5707963267948966);
}

/// The legend box in the corner the plot asks for; a null entry stands for the y = x diagonal.
void drawLegend(Canvas& canvas, const PlotSpec& plot, const Frame& f) {
    std::vector<const Series*> entries;
    for (const Series& s : plot.series)
        if (!s.label.empty()) entries.push_back(&s);
    if (plot.diagonal) entries.push_back(nullptr);
    if (entries.empty()) return;
    double w = 0;
    for (const Series* s : entries) w = std::max(w, canvas.textWidth(s ? s->label : "y = x", 11));
    const double rowH = 17, boxW = w + 38, boxH = rowH * entries.size() + 8;
    const double lx = plot.legend == LegendPosition::TopLeft ? f.left + 10 : f.left + f.pw - 10 - boxW;
    const double ly = plot.legend == LegendPosition::BottomRight ? f.top + f.ph - 10 - boxH : f.top + 10;
    canvas.rect(lx, ly, boxW, boxH, {1, 1, 1, 0.88});
    canvas.rectOutline(lx, ly, boxW, boxH, 0.8, {0.6, 0.6, 0.6, 1});
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const double cy = ly + 4 + rowH * (i + 0.5);
        const Series* s = entries[i];
        if (!s) {
            canvas.line(lx + 6, cy, lx + 26, cy, 1.4, {0.2, 0.2, 0.2, 0.9}, Stroke::Dashed);
        } else if (s->kind == SeriesKind::Bars) {
            canvas.rect(lx + 9, cy - 5, 14, 10, s->color);
        } else {
            if (s->kind == SeriesKind::Line)
                canvas.line(lx + 6, cy, lx + 26, cy, 2.0, s->color, s->dashed ? Stroke::Dashed : Stroke::Solid);
            Color c = s->color;
            c.a = 1.0;
            canvas.circle(lx + 16, cy, std::max(3.0, s->markerSize), c, s->hollow ? Fill::Hollow : Fill::Filled);
        }
        canvas.text(lx + 32, cy, s ? s->label : "y = x", 11, kText, HAlign::Left, VAlign::Middle);
    }
}

}  // namespace

void drawPlot(const PlotSpec& plot, const std::string& path) {
    Canvas canvas(path, plot.width, plot.height);
    canvas.fillBackground({1, 1, 1, 1});
    const Frame f = frameOf(plot);
    canvas.text(plot.width / 2.0, 10, plot.title, 15, kText, HAlign::Center, VAlign::Top, Weight::Bold);
    if (!plot.subtitle.empty())
        canvas.text(plot.width / 2.0, 32, plot.subtitle, 11, {0.3, 0.3, 0.3, 1}, HAlign::Center, VAlign::Top);

    cairo_t* cr = canvas.cr();
    cairo_save(cr);
    cairo_rectangle(cr, f.left, f.top, f.pw, f.ph);
    cairo_clip(cr);
    drawGridLines(canvas, plot, f);
    std::size_t barIndex = 0;
    for (const Series& s : plot.series) {
        if (s.kind == SeriesKind::Bars)
            drawBars(canvas, s, f, barIndex++);
        else if (s.kind == SeriesKind::Line)
            drawLine(canvas, s, f);
        else
            drawMarkers(canvas, s, f);
    }
    cairo_restore(cr);

    drawAxes(canvas, plot, f);
    drawLegend(canvas, plot, f);
    canvas.finish();
}

}  // namespace sensorplan::viz
