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
    void finish(bool fromZero) {
        if (!(lo <= hi)) lo = 0.0, hi = 1.0;
        if (fromZero) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
        if (hi - lo < 1e-12) {
            const double pad = std::max(1.0, std::abs(hi) * 0.1);
            lo -= pad;
            hi += pad;
        }
    }
};

}  // namespace

void drawPlot(const PlotSpec& plot, const std::string& path) {
    Canvas canvas(path, plot.width, plot.height);
    canvas.fillBackground({1, 1, 1, 1});

    // Which series are bars, and how many (they share each category slot).
    std::size_t barSeries = 0;
    for (const Series& s : plot.series)
        if (s.kind == SeriesKind::Bars) ++barSeries;

    Range xr, yr;
    for (const Series& s : plot.series) {
        for (double v : s.x) xr.add(v);
        for (double v : s.y) yr.add(v);
    }
    for (double h : plot.horizontalLines) yr.add(h);
    const bool categorical = barSeries > 0 || !plot.xCategories.empty();
    if (categorical) {
        const double n = std::max<double>(plot.xCategories.size(), xr.hi >= xr.lo ? xr.hi + 1 : 1);
        xr.lo = -0.5;
        xr.hi = n - 0.5;
    }
    xr.finish(false);
    yr.finish(barSeries > 0);
    if (plot.diagonal) {
        const double lo = std::min({xr.lo, yr.lo, 0.0}), hi = std::max(xr.hi, yr.hi);
        xr.lo = yr.lo = lo;
        xr.hi = yr.hi = hi;
    }
    if (!categorical) {  // a little air around the data
        const double px = (xr.hi - xr.lo) * 0.03, py = (yr.hi - yr.lo) * 0.03;
        if (!plot.diagonal) xr.lo -= px;
        xr.hi += px;
        if (!plot.diagonal && !(barSeries > 0)) yr.lo -= py;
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

    const double left = 72, right = 24, top = plot.subtitle.empty() ? 44 : 62, bottom = 58;
    const double pw = plot.width - left - right, ph = plot.height - top - bottom;
    const auto sx = [&](double x) { return left + (x - xr.lo) / (xr.hi - xr.lo) * pw; };
    const auto sy = [&](double y) { return top + ph - (y - yr.lo) / (yr.hi - yr.lo) * ph; };

    canvas.text(plot.width / 2.0, 10, plot.title, 15, kText, HAlign::Center, VAlign::Top, true);
    if (!plot.subtitle.empty())
        canvas.text(plot.width / 2.0, 32, plot.subtitle, 11, {0.3, 0.3, 0.3, 1}, HAlign::Center, VAlign::Top);

    // Grid lines and ticks.
    cairo_t* cr = canvas.cr();
    cairo_save(cr);
    cairo_rectangle(cr, left, top, pw, ph);
    cairo_clip(cr);
    for (double t : niceTicks(yr.lo, yr.hi)) canvas.line(left, sy(t), left + pw, sy(t), 1.0, kGrid);
    if (!categorical)
        for (double t : niceTicks(xr.lo, xr.hi)) canvas.line(sx(t), top, sx(t), top + ph, 1.0, kGrid);
    for (double h : plot.horizontalLines) canvas.line(left, sy(h), left + pw, sy(h), 1.2, {0.35, 0.35, 0.35, 1});
    if (plot.diagonal) {
        const double lo = std::max(xr.lo, yr.lo), hi = std::min(xr.hi, yr.hi);
        canvas.line(sx(lo), sy(lo), sx(hi), sy(hi), 1.4, {0.2, 0.2, 0.2, 0.9}, true);
    }

    // Data.
    std::size_t barIndex = 0;
    const double slot = 0.8 / std::max<std::size_t>(1, barSeries);
    for (const Series& s : plot.series) {
        const std::size_t n = std::min(s.x.size(), s.y.size());
        if (s.kind == SeriesKind::Bars) {
            for (std::size_t i = 0; i < n; ++i) {
                if (!std::isfinite(s.y[i])) continue;
                const double x0 = s.x[i] - 0.4 + slot * static_cast<double>(barIndex);
                const double base = std::clamp(0.0, yr.lo, yr.hi);
                const double y0 = sy(std::max(base, s.y[i])), y1 = sy(std::min(base, s.y[i]));
                canvas.rect(sx(x0) + 1, y0, sx(x0 + slot) - sx(x0) - 2, y1 - y0, s.color);
            }
            ++barIndex;
        } else if (s.kind == SeriesKind::Line) {
            canvas.setColor(s.color);
            cairo_set_line_width(cr, 2.0);
            if (s.dashed) {
                const double dash[] = {6.0, 4.0};
                cairo_set_dash(cr, dash, 2, 0.0);
            }
            bool open = false;
            for (std::size_t i = 0; i < n; ++i) {
                if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
                    open = false;
                    continue;
                }
                if (open)
                    cairo_line_to(cr, sx(s.x[i]), sy(s.y[i]));
                else
                    cairo_move_to(cr, sx(s.x[i]), sy(s.y[i]));
                open = true;
            }
            cairo_stroke(cr);
            cairo_set_dash(cr, nullptr, 0, 0.0);
            for (std::size_t i = 0; i < n; ++i)
                if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
                    canvas.circle(sx(s.x[i]), sy(s.y[i]), s.markerSize, s.color, s.hollow);
        } else {
            for (std::size_t i = 0; i < n; ++i)
                if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
                    canvas.circle(sx(s.x[i]), sy(s.y[i]), s.markerSize, s.color, s.hollow);
        }
    }
    cairo_restore(cr);

    // Axes, tick labels, axis labels.
    canvas.rectOutline(left, top, pw, ph, 1.2, kAxis);
    for (double t : niceTicks(yr.lo, yr.hi)) {
        canvas.line(left - 5, sy(t), left, sy(t), 1.2, kAxis);
        canvas.text(left - 8, sy(t), tickLabel(t), 11, kText, HAlign::Right, VAlign::Middle);
    }
    if (categorical) {
        for (std::size_t i = 0; i < plot.xCategories.size(); ++i) {
            const double x = sx(static_cast<double>(i));
            canvas.line(x, top + ph, x, top + ph + 5, 1.2, kAxis);
            canvas.text(x, top + ph + 8, plot.xCategories[i], 11, kText, HAlign::Center, VAlign::Top);
        }
    } else {
        for (double t : niceTicks(xr.lo, xr.hi)) {
            canvas.line(sx(t), top + ph, sx(t), top + ph + 5, 1.2, kAxis);
            canvas.text(sx(t), top + ph + 8, tickLabel(t), 11, kText, HAlign::Center, VAlign::Top);
        }
    }
    canvas.text(left + pw / 2.0, plot.height - 8, plot.xLabel, 13, kText, HAlign::Center, VAlign::Bottom);
    canvas.text(16, top + ph / 2.0, plot.yLabel, 13, kText, HAlign::Center, VAlign::Top, false, -1.5707963267948966);

    // Legend, top left inside the plot area.
    std::vector<const Series*> entries;
    for (const Series& s : plot.series)
        if (!s.label.empty()) entries.push_back(&s);
    if (plot.diagonal) entries.push_back(nullptr);
    if (!entries.empty()) {
        double w = 0;
        for (const Series* s : entries) w = std::max(w, canvas.textWidth(s ? s->label : "y = x", 11));
        const double rowH = 17, boxW = w + 38, boxH = rowH * entries.size() + 8;
        const double lx = plot.legend == LegendPosition::TopLeft ? left + 10 : left + pw - 10 - boxW;
        const double ly = plot.legend == LegendPosition::BottomRight ? top + ph - 10 - boxH : top + 10;
        canvas.rect(lx, ly, boxW, boxH, {1, 1, 1, 0.88});
        canvas.rectOutline(lx, ly, boxW, boxH, 0.8, {0.6, 0.6, 0.6, 1});
        for (std::size_t i = 0; i < entries.size(); ++i) {
            const double cy = ly + 4 + rowH * (i + 0.5);
            const Series* s = entries[i];
            if (!s) {
                canvas.line(lx + 6, cy, lx + 26, cy, 1.4, {0.2, 0.2, 0.2, 0.9}, true);
            } else if (s->kind == SeriesKind::Bars) {
                canvas.rect(lx + 9, cy - 5, 14, 10, s->color);
            } else {
                if (s->kind == SeriesKind::Line) canvas.line(lx + 6, cy, lx + 26, cy, 2.0, s->color, s->dashed);
                Color c = s->color;
                c.a = 1.0;
                canvas.circle(lx + 16, cy, std::max(3.0, s->markerSize), c, s->hollow);
            }
            canvas.text(lx + 32, cy, s ? s->label : "y = x", 11, kText, HAlign::Left, VAlign::Middle);
        }
    }
    canvas.finish();
}

}  // namespace sensorplan::viz
