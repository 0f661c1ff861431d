#include "sensorplan/viz/TaskPicture.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "Canvas.h"
#include "Outlines.h"
#include "Palette.h"
#include "Ticks.h"
#include "sensorplan/core/Angles.h"
#include "sensorplan/core/Text.h"

namespace sensorplan::viz {
namespace {

void checkInputs(const TaskPicture& p, const std::string& path) {
    imageFormatOf(path);
    if (p.cols <= 0 || p.rows <= 0)
        throw std::invalid_argument("drawTaskPicture: the grid is empty (" + std::to_string(p.cols) + " x " +
                                    std::to_string(p.rows) + ")");
    if (!(p.cellSize > 0.0) || !std::isfinite(p.cellSize))
        throw std::invalid_argument("drawTaskPicture: cell size " + formatNumber(p.cellSize) + " is not positive");
    const std::size_t cells = static_cast<std::size_t>(p.cols) * static_cast<std::size_t>(p.rows);
    if (!p.visits.empty() && p.visits.size() != cells)
        throw std::invalid_argument("drawTaskPicture: " + std::to_string(p.visits.size()) + " visit counts for " +
                                    std::to_string(cells) + " cells");
    if (!p.mapped.empty() && p.mapped.size() != cells)
        throw std::invalid_argument("drawTaskPicture: " + std::to_string(p.mapped.size()) + " mapped flags for " +
                                    std::to_string(cells) + " cells");
    if (p.goalCell && *p.goalCell >= cells)
        throw std::invalid_argument("drawTaskPicture: goal cell " + std::to_string(*p.goalCell) +
                                    " is outside the grid");
    if (p.pixelsPerCell != 0 && p.pixelsPerCell < 2)
        throw std::invalid_argument("drawTaskPicture: pixelsPerCell " + std::to_string(p.pixelsPerCell) + " < 2");
}

/// World (m) to picture (px): the view box (the grid, the poses and the paths) scaled to fit.
struct Layout {
    Eigen::AlignedBox2d view;
    double scale = 1.0;  // px per m
    double left = 64, top = 0, right = 24, bottomAxis = 40, legendH = 0, captionH = 0;
    int width = 0, height = 0;
    double panelW = 0, panelH = 0;

    double x(double wx) const { return left + (wx - view.min().x()) * scale; }
    double y(double wy) const { return top + (view.max().y() - wy) * scale; }
};

/// A run longer than this many tool points, or with more failed moves, is drawn as densities: a
/// path of more segments is a solid tangle (a UR5 proving a goal unreachable makes 150,000 moves).
constexpr std::size_t kMaxDrawnPath = 4000, kMaxDrawnFailures = 1500;

bool asDensity(const TaskPicture& p) {
    return p.toolPath.size() > kMaxDrawnPath || p.failed.size() > kMaxDrawnFailures;
}

/// @p points binned into squares of kDensityBin px, each shaded in @p col by the logarithm of its
/// count over the largest count (1 point: faint; the busiest square: solid).
constexpr double kDensityBin = 4.0;
void drawDensity(Canvas& c, const Layout& l, const std::vector<Eigen::Vector2d>& points, Color col) {
    if (points.empty()) return;
    const int cols = static_cast<int>(std::ceil(l.panelW / kDensityBin)) + 1;
    const int rows = static_cast<int>(std::ceil(l.panelH / kDensityBin)) + 1;
    std::vector<std::uint32_t> count(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), 0);
    std::uint32_t most = 0;
    for (const Eigen::Vector2d& q : points) {
        const int bx = static_cast<int>((l.x(q.x()) - l.left) / kDensityBin);
        const int by = static_cast<int>((l.y(q.y()) - l.top) / kDensityBin);
        if (bx < 0 || by < 0 || bx >= cols || by >= rows) continue;
        const std::size_t k =
            static_cast<std::size_t>(by) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(bx);
        most = std::max(most, ++count[k]);
    }
    const double top = std::log1p(static_cast<double>(most));
    for (int by = 0; by < rows; ++by)
        for (int bx = 0; bx < cols; ++bx) {
            const std::uint32_t k =
                count[static_cast<std::size_t>(by) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(bx)];
            if (k == 0) continue;
            col.a = 0.15 + 0.85 * std::log1p(static_cast<double>(k)) / top;
            c.rect(l.left + bx * kDensityBin, l.top + by * kDensityBin, kDensityBin, kDensityBin, col);
        }
}

Layout makeLayout(const TaskPicture& p, int legendLines) {
    Layout l;
    const Eigen::Vector2d gridMax = p.origin + p.cellSize * Eigen::Vector2d(p.cols, p.rows);
    l.view = Eigen::AlignedBox2d(p.origin, gridMax);
    for (const auto& pose : p.poses)
        for (const Eigen::Vector2d& q : pose.points)
            if (q.allFinite()) l.view.extend(q);
    for (const Eigen::Vector2d& q : p.toolPath)
        if (q.allFinite()) l.view.extend(q);
    for (const Eigen::Vector2d& q : p.startMotion)
        if (q.allFinite()) l.view.extend(q);
    if (p.goalPoint && p.goalPoint->allFinite()) l.view.extend(*p.goalPoint);
    const double pad = std::max(0.04 * l.view.sizes().maxCoeff(), 0.5 * p.cellSize);
    l.view = Eigen::AlignedBox2d(l.view.min() - Eigen::Vector2d::Constant(pad),
                                 l.view.max() + Eigen::Vector2d::Constant(pad));
    const double ppc = p.pixelsPerCell > 0 ? p.pixelsPerCell : std::clamp(640.0 / std::max(p.cols, p.rows), 3.0, 32.0);
    l.scale = ppc / p.cellSize;
    const double maxSide = std::max(900.0, 1.5 * ppc * std::max(p.cols, p.rows));
    l.scale = std::min(l.scale, maxSide / l.view.sizes().maxCoeff());
    l.panelW = l.view.sizes().x() * l.scale;
    l.panelH = l.view.sizes().y() * l.scale;
    l.top = p.title.empty() ? 16 : 40;
    l.legendH = 20.0 * legendLines + 8;
    l.captionH = p.caption.empty() ? 0 : 26;
    const double titleW = p.title.empty() ? 0.0 : Canvas::measureText(p.title, 15, Weight::Bold) + 32;
    l.width = static_cast<int>(std::ceil(std::max({l.left + l.panelW + l.right, 720.0, titleW})));
    l.height = static_cast<int>(std::ceil(l.top + l.panelH + l.bottomAxis + l.legendH + l.captionH + 10));
    return l;
}

void drawCells(Canvas& c, const Layout& l, const TaskPicture& p, std::uint32_t most) {
    const double cs = p.cellSize * l.scale;
    for (int row = 0; row < p.rows; ++row)
        for (int col = 0; col < p.cols; ++col) {
            const std::size_t k =
                static_cast<std::size_t>(row) * static_cast<std::size_t>(p.cols) + static_cast<std::size_t>(col);
            const double x0 = l.x(p.origin.x() + col * p.cellSize), y0 = l.y(p.origin.y() + (row + 1) * p.cellSize);
            Color fill = palette::kFree;
            if (!p.mapped.empty() && !p.mapped[k]) fill = palette::kNoVertex;
            if (!p.visits.empty() && p.visits[k] > 0) fill = palette::visitTint(double(p.visits[k]) / most);
            c.rect(x0, y0, cs, cs, fill);
        }
    if (cs >= 5) {
        for (int col = 0; col <= p.cols; ++col) {
            const double x = l.x(p.origin.x() + col * p.cellSize);
            c.line(x, l.y(p.origin.y()), x, l.y(p.origin.y() + p.rows * p.cellSize), 0.5, palette::kGridLine);
        }
        for (int row = 0; row <= p.rows; ++row) {
            const double y = l.y(p.origin.y() + row * p.cellSize);
            c.line(l.x(p.origin.x()), y, l.x(p.origin.x() + p.cols * p.cellSize), y, 0.5, palette::kGridLine);
        }
    }
    c.rectOutline(l.x(p.origin.x()), l.y(p.origin.y() + p.rows * p.cellSize), p.cols * cs, p.rows * cs, 1.0,
                  palette::kCut);
}

void drawVisitNumbers(Canvas& c, const Layout& l, const TaskPicture& p) {
    const double cs = p.cellSize * l.scale;
    if (p.visits.empty() || cs < 8) return;  // too small to read
    for (std::size_t k = 0; k < p.visits.size(); ++k) {
        if (p.visits[k] == 0) continue;
        const int col = static_cast<int>(k % static_cast<std::size_t>(p.cols));
        const int row = static_cast<int>(k / static_cast<std::size_t>(p.cols));
        c.text(l.x(p.origin.x() + (col + 0.5) * p.cellSize), l.y(p.origin.y() + (row + 0.5) * p.cellSize),
               std::to_string(p.visits[k]), std::min(12.0, 0.45 * cs), palette::kText, HAlign::Center, VAlign::Middle,
               Weight::Bold);
    }
}

void drawPolyline(Canvas& c, const Layout& l, const std::vector<Eigen::Vector2d>& pts, double width, const Color& col,
                  Stroke stroke) {
    for (std::size_t i = 1; i < pts.size(); ++i)
        c.line(l.x(pts[i - 1].x()), l.y(pts[i - 1].y()), l.x(pts[i].x()), l.y(pts[i].y()), width, col, stroke);
}

void drawRun(Canvas& c, const Layout& l, const TaskPicture& p) {
    // Poses along the way first, so the start and end lie on top.
    using Kind = TaskPicture::Pose::Kind;
    for (auto kind : {Kind::Along, Kind::End, Kind::Written, Kind::Start})
        for (const auto& pose : p.poses) {
            if (pose.kind != kind) continue;
            const Color col = kind == Kind::Start || kind == Kind::Written ? palette::kStart
                              : kind == Kind::End                          ? palette::kArmEnd
                                                                           : palette::kArmAlong;
            drawPolyline(c, l, pose.points, kind == Kind::Along || kind == Kind::Written ? 2.0 : 3.0, col,
                         kind == Kind::End || kind == Kind::Written ? Stroke::Dashed : Stroke::Solid);
            for (std::size_t i = 0; i < pose.points.size(); ++i)
                c.circle(l.x(pose.points[i].x()), l.y(pose.points[i].y()), i == 0 ? 4.5 : 2.5, col);
        }
    drawPolyline(c, l, p.startMotion, 2.0, palette::kStart, Stroke::Dashed);
    const std::size_t n = p.toolPath.size();
    if (asDensity(p)) {  // a long run: where the tool went and where it failed, not every segment
        drawDensity(c, l, p.toolPath, palette::pathColor(0.5));
        drawDensity(c, l, p.failed, palette::kClosed);
    } else {
        for (std::size_t i = 1; i < n; ++i)
            c.line(l.x(p.toolPath[i - 1].x()), l.y(p.toolPath[i - 1].y()), l.x(p.toolPath[i].x()),
                   l.y(p.toolPath[i].y()), 2.0, palette::pathColor(double(i) / double(n)));
        for (const Eigen::Vector2d& f : p.failed) {
            const double x = l.x(f.x()), y = l.y(f.y());
            c.line(x - 4, y - 4, x + 4, y + 4, 2.0, palette::kClosed);
            c.line(x - 4, y + 4, x + 4, y - 4, 2.0, palette::kClosed);
        }
    }
    if (p.goalCell) {
        const int col = static_cast<int>(*p.goalCell % static_cast<std::size_t>(p.cols));
        const int row = static_cast<int>(*p.goalCell / static_cast<std::size_t>(p.cols));
        const double cs = p.cellSize * l.scale;
        c.rectOutline(l.x(p.origin.x() + col * p.cellSize), l.y(p.origin.y() + (row + 1) * p.cellSize), cs, cs, 3.0,
                      palette::kGoal);
    }
    if (p.goalPoint) c.circle(l.x(p.goalPoint->x()), l.y(p.goalPoint->y()), 5, palette::kGoal);
    if (!p.toolPath.empty()) c.circle(l.x(p.toolPath.front().x()), l.y(p.toolPath.front().y()), 5, palette::kStart);
}

void drawAxes(Canvas& c, const Layout& l) {
    const double bottom = l.top + l.panelH;
    c.rectOutline(l.left, l.top, l.panelW, l.panelH, 1.0, palette::kText);
    const double step = tickStep(l.view.sizes().maxCoeff(), 8);
    forEachTick(l.view.min().x(), l.view.max().x(), step, [&](double v, const std::string& label) {
        c.line(l.x(v), bottom, l.x(v), bottom + 5, 1.0, palette::kText);
        c.text(l.x(v), bottom + 7, label, 10, palette::kText, HAlign::Center, VAlign::Top);
    });
    forEachTick(l.view.min().y(), l.view.max().y(), step, [&](double v, const std::string& label) {
        c.line(l.left - 5, l.y(v), l.left, l.y(v), 1.0, palette::kText);
        c.text(l.left - 7, l.y(v), label, 10, palette::kText, HAlign::Right, VAlign::Middle);
    });
    c.text(l.left + l.panelW / 2, bottom + 22, "x (m)", 11, palette::kText, HAlign::Center, VAlign::Top);
    c.text(l.left - 46, l.top + l.panelH / 2, "y (m)", 11, palette::kText, HAlign::Center, VAlign::Middle,
           Weight::Normal, -kPi / 2);
}

/// The legend: only the marks this picture has, so every mark drawn is named.
struct LegendEntry {
    std::string label;
    std::function<void(Canvas&, double, double)> swatch;
};

std::vector<LegendEntry> legendEntries(const TaskPicture& p) {
    std::vector<LegendEntry> out;
    auto has = [&](TaskPicture::Pose::Kind k) {
        return std::any_of(p.poses.begin(), p.poses.end(), [k](const auto& pose) { return pose.kind == k; });
    };
    if (!p.visits.empty())
        out.push_back({"cleaned (darker: more visits)",
                       [](Canvas& c, double x, double y) { c.rect(x, y, 16, 14, palette::visitTint(0.6)); }});
    // A white cell: some configuration reaches it, and it was not cleaned (or nothing is cleaned).
    bool white = false;
    for (std::size_t k = 0; k < static_cast<std::size_t>(p.rows) * static_cast<std::size_t>(p.cols) && !white; ++k)
        white = (p.mapped.empty() || p.mapped[k]) && (p.visits.empty() || p.visits[k] == 0);
    if (white)
        out.push_back(
            {p.visits.empty() ? "within reach" : "within reach, not cleaned", [](Canvas& c, double x, double y) {
                 c.rect(x, y, 16, 14, palette::kFree);
                 c.rectOutline(x, y, 16, 14, 0.8, palette::kGridLine);
             }});
    if (!p.mapped.empty() && std::find(p.mapped.begin(), p.mapped.end(), 0) != p.mapped.end())
        out.push_back({"no configuration reaches the cell",
                       [](Canvas& c, double x, double y) { c.rect(x, y, 16, 14, palette::kNoVertex); }});
    if (!p.obstacleEdges.empty())
        out.push_back({"obstacle cut at z = " + formatNumber(p.sectionZ, 4) + " m", [](Canvas& c, double x, double y) {
                           c.rect(x, y, 16, 14, palette::kObstacle);
                           c.rectOutline(x, y, 16, 14, 1.2, palette::kObstacleEdge);
                       }});
    if (!p.toolPath.empty() && asDensity(p))
        out.push_back({p.pathLabel + ", " + std::to_string(p.toolPath.size()) + " points, as density (log scale)",
                       [](Canvas& c, double x, double y) { c.rect(x, y, 16, 14, palette::pathColor(0.5)); }});
    else if (!p.toolPath.empty())
        out.push_back({p.pathLabel + " (early -> late)", [](Canvas& c, double x, double y) {
                           c.line(x, y + 7, x + 8, y + 7, 3, palette::pathColor(0));
                           c.line(x + 8, y + 7, x + 16, y + 7, 3, palette::pathColor(1));
                       }});
    if (!p.failed.empty() && asDensity(p))
        out.push_back({"failed moves (their targets), " + std::to_string(p.failed.size()) + ", as density (log scale)",
                       [](Canvas& c, double x, double y) { c.rect(x, y, 16, 14, palette::kClosed); }});
    else if (!p.failed.empty())
        out.push_back({p.failedLabel, [](Canvas& c, double x, double y) {
                           c.line(x + 4, y + 3, x + 12, y + 11, 2, palette::kClosed);
                           c.line(x + 4, y + 11, x + 12, y + 3, 2, palette::kClosed);
                       }});
    if (has(TaskPicture::Pose::Kind::Start))
        out.push_back({has(TaskPicture::Pose::Kind::Written) ? "arm at the start vertex" : "arm at the start",
                       [](Canvas& c, double x, double y) { c.line(x, y + 7, x + 16, y + 7, 3, palette::kStart); }});
    if (has(TaskPicture::Pose::Kind::Written))
        out.push_back(
            {"the start as written (dashed), its motion to the start vertex", [](Canvas& c, double x, double y) {
                 c.line(x, y + 7, x + 16, y + 7, 2, palette::kStart, Stroke::Dashed);
             }});
    if (has(TaskPicture::Pose::Kind::Along))
        out.push_back({"arm along the way",
                       [](Canvas& c, double x, double y) { c.line(x, y + 7, x + 16, y + 7, 2, palette::kArmAlong); }});
    if (has(TaskPicture::Pose::Kind::End))
        out.push_back({"arm at the end", [](Canvas& c, double x, double y) {
                           c.line(x, y + 7, x + 16, y + 7, 3, palette::kArmEnd, Stroke::Dashed);
                       }});
    if (p.goalCell)
        out.push_back(
            {"goal cell", [](Canvas& c, double x, double y) { c.rectOutline(x + 1, y, 14, 14, 3, palette::kGoal); }});
    if (p.goalPoint)
        out.push_back({"goal", [](Canvas& c, double x, double y) { c.circle(x + 8, y + 7, 5, palette::kGoal); }});
    return out;
}

/// Lays the entries out in lines no wider than the picture; @return the number of lines.
int placeLegend(Canvas* c, const std::vector<LegendEntry>& entries, double width, double x0, double y0) {
    double x = x0, y = y0;
    int lines = entries.empty() ? 0 : 1;
    for (const LegendEntry& e : entries) {
        const double w = 22 + Canvas::measureText(e.label, 11) + 16;
        if (x > x0 && x + w > width - 8) {
            x = x0;
            y += 20;
            ++lines;
        }
        if (c != nullptr) {
            e.swatch(*c, x, y);
            c->text(x + 22, y + 7, e.label, 11, palette::kText, HAlign::Left, VAlign::Middle);
        }
        x += w;
    }
    return lines;
}

}  // namespace

void drawTaskPicture(const TaskPicture& p, const std::string& path) {
    checkInputs(p, path);
    const std::vector<LegendEntry> entries = legendEntries(p);
    // Two passes over the legend: count its lines at the width the grid alone needs, then draw.
    Layout l = makeLayout(p, 1);
    const int lines = placeLegend(nullptr, entries, l.width, 16, 0);
    l = makeLayout(p, lines);

    std::uint32_t most = 1;
    for (std::uint32_t v : p.visits) most = std::max(most, v);

    Canvas canvas(path, l.width, l.height);
    canvas.fillBackground(palette::kBackground);
    if (!p.title.empty())
        canvas.text(l.width / 2.0, 12, p.title, 15, palette::kText, HAlign::Center, VAlign::Top, Weight::Bold);
    cairo_t* cr = canvas.cr();
    cairo_save(cr);
    cairo_rectangle(cr, l.left, l.top, l.panelW, l.panelH);
    cairo_clip(cr);
    drawCells(canvas, l, p, most);
    drawOutlines(
        canvas, p.obstacleEdges, [&l](const Eigen::Vector2d& q) { return Eigen::Vector2d(l.x(q.x()), l.y(q.y())); },
        l.top, l.top + l.panelH);
    drawRun(canvas, l, p);
    if (p.visitNumbers) drawVisitNumbers(canvas, l, p);
    cairo_restore(cr);
    drawAxes(canvas, l);
    placeLegend(&canvas, entries, l.width, 16, l.top + l.panelH + l.bottomAxis + 4);
    if (!p.caption.empty())
        canvas.text(16, l.top + l.panelH + l.bottomAxis + l.legendH + 4, p.caption, 12, palette::kText, HAlign::Left,
                    VAlign::Top);
    canvas.finish();
}

}  // namespace sensorplan::viz
