#include "sensorplan/viz/SheetPicture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Canvas.h"
#include "Outlines.h"
#include "Palette.h"
#include "Ticks.h"
#include "sensorplan/core/Angles.h"

namespace sensorplan::viz {

namespace {

void checkInputs(const SheetGraph& graph, const SearchResult& result, const SheetPictureOptions& options,
                 const std::string& path) {
    imageFormatOf(path);
    if (graph.arm().dof() != 2 || graph.sheetCount() != 2)
        throw std::invalid_argument("drawSheetExploration: the graph is not a 2-link arm's sheet graph (" +
                                    std::to_string(graph.arm().dof()) + " links)");
    if (options.cellSize < 4)
        throw std::invalid_argument("drawSheetExploration: cellSize " + std::to_string(options.cellSize) + " < 4");
    for (VertexId v : result.trajectory)
        if (!graph.isVertex(v))
            throw std::invalid_argument("drawSheetExploration: trajectory vertex " + std::to_string(v) +
                                        " is not a vertex of the sheet graph");
    if (options.goalCell && *options.goalCell >= graph.grid().cellCount())
        throw std::invalid_argument("drawSheetExploration: goal cell " + std::to_string(*options.goalCell) +
                                    " is not a cell of the task grid");
}

/// Where things go: three panels (task space, elbow-up sheet, elbow-down sheet) side by side, each
/// with the task grid's x axis in metres below it (a sheet vertex sits at its tool point's cell),
/// the y axis in metres left of the first. Cell (x, y) is drawn with the task y axis pointing up.
struct Layout {
    const TaskGrid& grid;
    double cs, margin = 18, gap = 44, titleH, headH = 22, axisH = 34, axisW = 44, legendH = 46, captionH = 24;
    int W, H;
    double panelW, panelH;
    int width = 0, height = 0;
    double top = 0, panelX[3] = {0, 0, 0};

    Layout(const TaskGrid& g, const SheetPictureOptions& options)
        : grid(g),
          cs(options.cellSize),
          titleH(options.title.empty() ? 0 : 30),
          W(g.width()),
          H(g.height()),
          panelW(W * cs),
          panelH(H * cs) {
        const double titleW =
            options.title.empty() ? 0.0 : Canvas::measureText(options.title, 15, Weight::Bold) + 2 * margin;
        width = static_cast<int>(std::ceil(std::max({2 * margin + axisW + 3 * panelW + 2 * gap, 760.0, titleW})));
        height = static_cast<int>(std::ceil(titleH + headH + panelH + axisH + legendH + captionH + margin));
        top = titleH + headH;
        const double left = axisW + (width - axisW - (3 * panelW + 2 * gap)) / 2.0;
        panelX[0] = left;
        panelX[1] = left + panelW + gap;
        panelX[2] = left + 2 * (panelW + gap);
    }
    double cellX(int panel, std::size_t c) const { return panelX[panel] + grid.x(c) * cs; }
    double cellY(std::size_t c) const { return top + (H - 1 - grid.y(c)) * cs; }
    double centreX(int panel, std::size_t c) const { return cellX(panel, c) + cs / 2; }
    double centreY(std::size_t c) const { return cellY(c) + cs / 2; }
    double taskX(double x) const { return panelX[0] + (x - grid.origin().x()) / grid.cellSize() * cs; }
    double taskY(double y) const { return top + panelH - (y - grid.origin().y()) / grid.cellSize() * cs; }
};

/// The sheet panel (1 or 2) of vertex @p v.
int panelOf(const SheetGraph& graph, VertexId v) {
    return graph.elbow(v) == Elbow::Up ? 1 : 2;
}

/// Visits per vertex and per task cell, and the most visits of a cell (at least 1).
struct Visits {
    std::vector<std::uint32_t> vertex, cell;
    std::uint32_t most = 1;
};

Visits countVisits(const SheetGraph& graph, const SearchResult& result) {
    Visits v{std::vector<std::uint32_t>(static_cast<std::size_t>(graph.idBound()), 0),
             std::vector<std::uint32_t>(graph.grid().cellCount(), 0), 1};
    for (VertexId x : result.trajectory) {
        ++v.vertex[x];
        ++v.cell[graph.cell(x)];
    }
    for (std::uint32_t c : v.cell) v.most = std::max(v.most, c);
    return v;
}

void drawHeader(Canvas& canvas, const Layout& l, const SheetPictureOptions& options) {
    canvas.fillBackground(palette::kBackground);
    if (!options.title.empty())
        canvas.text(l.width / 2.0, 10, options.title, 15, palette::kText, HAlign::Center, VAlign::Top, Weight::Bold);
    // PlanarArm: elbow up is theta2 < 0, elbow down theta2 > 0 (thesis fig. 4-2).
    const char* heads[3] = {"task space", "elbow-up sheet (\u03b82 < 0)", "elbow-down sheet (\u03b82 > 0)"};
    for (int k = 0; k < 3; ++k)
        canvas.text(l.panelX[k] + l.panelW / 2, l.top - 6, heads[k], 12, palette::kText, HAlign::Center, VAlign::Bottom,
                    Weight::Bold);
}

/// Task cells (no IK solution, visited, free) and sheet vertices (missing, in collision, visited,
/// free), then the grid lines of all three panels.
void drawCells(Canvas& canvas, const Layout& l, const SheetGraph& graph, const Visits& visits,
               const SheetPictureOptions& options) {
    const double cs = l.cs;
    for (std::size_t c = 0; c < l.grid.cellCount(); ++c) {
        const bool any = !graph.group(c).empty();
        canvas.rect(l.cellX(0, c), l.cellY(c), cs, cs,
                    !any                 ? palette::kNoVertex
                    : visits.cell[c] > 0 ? palette::visitTint(double(visits.cell[c]) / visits.most)
                                         : palette::kFree);
        for (int e = 0; e < 2; ++e) {
            const VertexId v = graph.vertexAt(c, 0, e == 0 ? Elbow::Up : Elbow::Down);
            Color fill = palette::kNoVertex;
            if (v != kNoVertex) {
                const Eigen::VectorXd q = graph.configuration(v);
                if (options.collides && options.collides(q))
                    fill = palette::kBlocked;
                else if (visits.vertex[v] > 0)
                    fill = palette::visitTint(double(visits.vertex[v]) / visits.most);
                else
                    fill = palette::kFree;
            }
            canvas.rect(l.cellX(1 + e, c), l.cellY(c), cs, cs, fill);
        }
    }
    for (int k = 0; k < 3; ++k) {
        for (int x = 0; x <= l.W; ++x)
            canvas.line(l.panelX[k] + x * cs, l.top, l.panelX[k] + x * cs, l.top + l.panelH, 0.5, palette::kGridLine);
        for (int y = 0; y <= l.H; ++y)
            canvas.line(l.panelX[k], l.top + y * cs, l.panelX[k] + l.panelW, l.top + y * cs, 0.5, palette::kGridLine);
    }
}

/// Discs and footprints, clipped to the task panel.
void drawObstacles(Canvas& canvas, const Layout& l, const SheetPictureOptions& options) {
    const double cs = l.cs, size = l.grid.cellSize();
    cairo_t* cr = canvas.cr();
    cairo_save(cr);
    cairo_rectangle(cr, l.panelX[0], l.top, l.panelW, l.panelH);
    cairo_clip(cr);
    for (const Circle& d : options.discs)
        canvas.circle(l.taskX(d.centre.x()), l.taskY(d.centre.y()), d.radius / size * cs, palette::kDisc);
    for (const Eigen::AlignedBox2d& b : options.footprints)
        canvas.rect(l.taskX(b.min().x()), l.taskY(b.max().y()), (b.max().x() - b.min().x()) / size * cs,
                    (b.max().y() - b.min().y()) / size * cs, palette::kDisc);
    drawOutlines(
        canvas, options.outline,
        [&l](const Eigen::Vector2d& p) { return Eigen::Vector2d(l.taskX(p.x()), l.taskY(p.y())); }, l.top,
        l.top + l.panelH);
    cairo_restore(cr);
}

/// The task-space trace of the end effector, and each sheet's part of the trajectory; an elbow
/// change is a diamond on both sheets.
void drawPaths(Canvas& canvas, const Layout& l, const SheetGraph& graph, const SearchResult& result) {
    const double cs = l.cs;
    cairo_t* cr = canvas.cr();
    const std::size_t segments = result.trajectory.empty() ? 0 : result.trajectory.size() - 1;
    const double lw = std::max(1.5, cs * 0.12);
    for (std::size_t i = 0; i < segments; ++i) {
        const VertexId a = result.trajectory[i], b = result.trajectory[i + 1];
        const Color col = palette::pathColor(segments > 1 ? double(i) / (segments - 1) : 1.0);
        const std::size_t ca = graph.cell(a), cb = graph.cell(b);
        if (ca != cb) canvas.line(l.centreX(0, ca), l.centreY(ca), l.centreX(0, cb), l.centreY(cb), lw, col);
        const int sa = panelOf(graph, a), sb = panelOf(graph, b);
        if (sa == sb) {
            canvas.line(l.centreX(sa, ca), l.centreY(ca), l.centreX(sa, cb), l.centreY(cb), lw, col);
        } else {
            for (int panel : {sa, sb}) {
                const double x = l.centreX(panel, ca), y = l.centreY(ca), r = cs * 0.35;
                canvas.setColor(col);
                cairo_move_to(cr, x, y - r);
                cairo_line_to(cr, x + r, y);
                cairo_line_to(cr, x, y + r);
                cairo_line_to(cr, x - r, y);
                cairo_close_path(cr);
                cairo_fill(cr);
            }
        }
    }
}

/// Failed attempts: a red bar between the cells (same sheet) or a red cross (elbow change).
void drawFailedAttempts(Canvas& canvas, const Layout& l, const SheetGraph& graph, const SearchResult& result) {
    const double cs = l.cs;
    for (const Attempt& at : result.attempts) {
        if (at.ok || !graph.isVertex(at.from) || !graph.isVertex(at.to)) continue;
        const std::size_t ca = graph.cell(at.from), cb = graph.cell(at.to);
        const int panel = panelOf(graph, at.from);
        if (ca == cb) {
            const double x = l.centreX(panel, ca), y = l.centreY(ca), r = cs * 0.25;
            canvas.line(x - r, y - r, x + r, y + r, 2, palette::kClosed);
            canvas.line(x - r, y + r, x + r, y - r, 2, palette::kClosed);
        } else {
            const double mx = (l.centreX(panel, ca) + l.centreX(panel, cb)) / 2,
                         my = (l.centreY(ca) + l.centreY(cb)) / 2;
            const double dx = l.centreX(panel, cb) - l.centreX(panel, ca), dy = l.centreY(cb) - l.centreY(ca);
            const double len = std::hypot(dx, dy), h = cs * 0.4;
            if (len > 0)
                canvas.line(mx - dy / len * h, my + dx / len * h, mx + dy / len * h, my - dx / len * h, 3,
                            palette::kClosed);
        }
    }
}

/// The arm at the start (solid) and at the end (dashed).
void drawArms(Canvas& canvas, const Layout& l, const SheetGraph& graph, const SearchResult& result) {
    const double cs = l.cs;
    const auto drawArm = [&](VertexId v, Stroke stroke) {
        const bool dashed = stroke == Stroke::Dashed;
        const std::vector<Eigen::Vector2d> joints = graph.arm().jointPositions(graph.configuration(v));
        for (std::size_t i = 0; i + 1 < joints.size(); ++i)
            canvas.line(l.taskX(joints[i].x()), l.taskY(joints[i].y()), l.taskX(joints[i + 1].x()),
                        l.taskY(joints[i + 1].y()), std::max(2.0, cs * 0.2),
                        dashed ? Color{0.1, 0.1, 0.1, 0.7} : palette::kStart, stroke);
        for (const Eigen::Vector2d& p : joints)
            canvas.circle(l.taskX(p.x()), l.taskY(p.y()), std::max(2.5, cs * 0.18), palette::kText);
        if (dashed) return;
        // The joints named at the start pose: theta1 at the shoulder, theta2 at the elbow.
        for (std::size_t i = 0; i + 1 < joints.size(); ++i)
            canvas.text(l.taskX(joints[i].x()) + 5, l.taskY(joints[i].y()) - 4, "\u03b8" + std::to_string(i + 1), 11,
                        palette::kText, HAlign::Left, VAlign::Bottom, Weight::Bold);
    };
    if (!result.trajectory.empty()) {
        if (result.trajectory.size() > 1) drawArm(result.trajectory.back(), Stroke::Dashed);
        drawArm(result.trajectory.front(), Stroke::Solid);
    }
}

/// Visit counts on the sheets, then the goal and start markers.
void drawMarkers(Canvas& canvas, const Layout& l, const SheetGraph& graph, const SearchResult& result,
                 const Visits& visits, const SheetPictureOptions& options) {
    const double cs = l.cs;
    if (cs >= 14)
        for (VertexId v = 0; v < graph.idBound(); ++v)
            if (visits.vertex[v] > 0)
                canvas.text(l.cellX(panelOf(graph, v), graph.cell(v)) + 1.5, l.cellY(graph.cell(v)) + 0.5,
                            std::to_string(visits.vertex[v]), cs * 0.38, palette::kCount, HAlign::Left, VAlign::Top);
    const double r = std::max(3.0, cs * 0.32);
    if (options.goalCell) {
        const std::size_t g = *options.goalCell;
        canvas.rectOutline(l.cellX(0, g) + 1, l.cellY(g) + 1, cs - 2, cs - 2, 2.5, palette::kGoal);
        for (VertexId v : graph.group(g)) {
            const int panel = panelOf(graph, v);
            canvas.rect(l.centreX(panel, g) - r, l.centreY(g) - r, 2 * r, 2 * r, palette::kGoal);
        }
    }
    if (!result.trajectory.empty()) {
        const VertexId s = result.trajectory.front();
        canvas.circle(l.centreX(panelOf(graph, s), graph.cell(s)), l.centreY(graph.cell(s)), r, palette::kStart);
    }
}

/// Metre ticks: x below every panel (the sheets' cells are task cells), y left of the task panel.
void drawAxes(Canvas& canvas, const Layout& l) {
    const Eigen::Vector2d lo = l.grid.origin();
    const Eigen::Vector2d hi = lo + l.grid.cellSize() * Eigen::Vector2d(l.W, l.H);
    const double step = tickStep(std::max(hi.x() - lo.x(), hi.y() - lo.y()), 6);
    const double bottom = l.top + l.panelH;
    for (int k = 0; k < 3; ++k) {
        const double shift = l.panelX[k] - l.panelX[0];
        forEachTick(lo.x(), hi.x(), step, [&](double v, const std::string& label) {
            const double x = l.taskX(v) + shift;
            canvas.line(x, bottom, x, bottom + 4, 1.0, palette::kText);
            canvas.text(x, bottom + 5, label, 9, palette::kText, HAlign::Center, VAlign::Top);
        });
        canvas.text(l.panelX[k] + l.panelW / 2, bottom + 18, "x (m)", 10, palette::kText, HAlign::Center, VAlign::Top);
    }
    forEachTick(lo.y(), hi.y(), step, [&](double v, const std::string& label) {
        canvas.line(l.panelX[0] - 4, l.taskY(v), l.panelX[0], l.taskY(v), 1.0, palette::kText);
        canvas.text(l.panelX[0] - 6, l.taskY(v), label, 9, palette::kText, HAlign::Right, VAlign::Middle);
    });
    canvas.text(l.panelX[0] - l.axisW + 4, l.top + l.panelH / 2, "y (m)", 10, palette::kText, HAlign::Center,
                VAlign::Middle, Weight::Normal, -kPi / 2);
}

/// Two legend lines, then the caption (a summary of the result unless given).
void drawLegendAndCaption(Canvas& canvas, const Layout& l, const SearchResult& result, const Visits& visits,
                          const SheetPictureOptions& options) {
    double lx = l.margin, ly = l.top + l.panelH + l.axisH + 8;
    const auto entry = [&](const std::string& label, auto swatch) {
        swatch(lx, ly);
        canvas.text(lx + 22, ly + 7, label, 11, palette::kText, HAlign::Left, VAlign::Middle);
        lx += 22 + canvas.textWidth(label, 11) + 14;
    };
    entry("no IK solution", [&](double x, double y) { canvas.rect(x, y, 16, 14, palette::kNoVertex); });
    entry("vertex in collision", [&](double x, double y) { canvas.rect(x, y, 16, 14, palette::kBlocked); });
    if (!options.discs.empty())
        entry("disc obstacle", [&](double x, double y) { canvas.circle(x + 8, y + 7, 7, palette::kDisc); });
    if (!options.footprints.empty())
        entry("obstacle (bounding box)", [&](double x, double y) { canvas.rect(x + 1, y, 14, 14, palette::kDisc); });
    if (!options.outline.empty())
        entry("obstacle cut at the arm's plane", [&](double x, double y) {
            canvas.rect(x, y, 16, 14, palette::kObstacle);
            canvas.rectOutline(x, y, 16, 14, 1.2, palette::kObstacleEdge);
        });
    entry("visited (number = visits)", [&](double x, double y) { canvas.rect(x, y, 16, 14, palette::visitTint(0.6)); });
    entry("failed attempt", [&](double x, double y) { canvas.line(x + 8, y, x + 8, y + 14, 3, palette::kClosed); });
    lx = l.margin;
    ly += 20;
    entry("path (early -> late)", [&](double x, double y) {
        canvas.line(x, y + 7, x + 8, y + 7, 3, palette::pathColor(0));
        canvas.line(x + 8, y + 7, x + 16, y + 7, 3, palette::pathColor(1));
    });
    entry("elbow change", [&](double x, double y) { canvas.rect(x + 4, y + 3, 8, 8, palette::pathColor(0.5)); });
    entry("arm at start / end (dashed)",
          [&](double x, double y) { canvas.line(x, y + 7, x + 16, y + 7, 3, palette::kStart); });
    entry("start", [&](double x, double y) { canvas.circle(x + 8, y + 7, 6, palette::kStart); });
    if (options.goalCell) entry("goal", [&](double x, double y) { canvas.rect(x + 2, y + 1, 12, 12, palette::kGoal); });
    std::string caption = options.caption;
    if (caption.empty()) {
        std::size_t cells = 0;
        for (std::uint32_t c : visits.cell) cells += c > 0 ? 1 : 0;
        caption = std::to_string(result.moves) + " moves, " + std::to_string(result.failedMoves) +
                  " failed attempts, " + std::to_string(cells) + " task cells visited";
        if (result.reached) caption += ", goal reached";
        if (result.unreachable && options.goalCell) caption += ", goal proved unreachable";
    }
    canvas.text(l.margin, ly + 24, caption, 12, palette::kText, HAlign::Left, VAlign::Top);
}

}  // namespace

void drawSheetExploration(const SheetGraph& graph, const SearchResult& result, const SheetPictureOptions& options,
                          const std::string& path) {
    checkInputs(graph, result, options, path);
    const Layout layout(graph.grid(), options);
    Canvas canvas(path, layout.width, layout.height);
    drawHeader(canvas, layout, options);
    const Visits visits = countVisits(graph, result);
    drawCells(canvas, layout, graph, visits, options);
    drawObstacles(canvas, layout, options);
    drawPaths(canvas, layout, graph, result);
    drawFailedAttempts(canvas, layout, graph, result);
    drawArms(canvas, layout, graph, result);
    drawMarkers(canvas, layout, graph, result, visits, options);
    drawAxes(canvas, layout);
    drawLegendAndCaption(canvas, layout, result, visits, options);
    canvas.finish();
}

}  // namespace sensorplan::viz
