#include "sensorplan/viz/SheetPicture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Canvas.h"
#include "Palette.h"

namespace sensorplan::viz {

void drawSheetExploration(const SheetGraph& graph, const SearchResult& result, const SheetPictureOptions& options,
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
    const TaskGrid& grid = graph.grid();
    if (options.goalCell && *options.goalCell >= grid.cellCount())
        throw std::invalid_argument("drawSheetExploration: goal cell " + std::to_string(*options.goalCell) +
                                    " is not a cell of the task grid");

    const int W = grid.width(), H = grid.height();
    const double cs = options.cellSize, gap = 34, margin = 18;
    const double titleH = options.title.empty() ? 0 : 30, headH = 22, legendH = 46, captionH = 24;
    const double panelW = W * cs, panelH = H * cs;
    const double titleW = options.title.empty() ? 0.0 : Canvas::measureText(options.title, 15, true) + 2 * margin;
    const int width = static_cast<int>(std::ceil(std::max({2 * margin + 3 * panelW + 2 * gap, 760.0, titleW})));
    const int height = static_cast<int>(std::ceil(titleH + headH + panelH + legendH + captionH + margin));
    Canvas canvas(path, width, height);
    canvas.fillBackground(palette::kBackground);
    if (!options.title.empty())
        canvas.text(width / 2.0, 10, options.title, 15, palette::kText, HAlign::Center, VAlign::Top, true);

    const double top = titleH + headH;
    const double left = (width - (3 * panelW + 2 * gap)) / 2.0;
    const double panelX[3] = {left, left + panelW + gap, left + 2 * (panelW + gap)};
    const char* heads[3] = {"task space", "elbow-up sheet", "elbow-down sheet"};
    for (int k = 0; k < 3; ++k)
        canvas.text(panelX[k] + panelW / 2, top - 6, heads[k], 12, palette::kText, HAlign::Center, VAlign::Bottom,
                    true);

    // Cell (x, y) is drawn with the task y axis pointing up.
    const auto cellX = [&](int panel, std::size_t c) { return panelX[panel] + grid.x(c) * cs; };
    const auto cellY = [&](std::size_t c) { return top + (H - 1 - grid.y(c)) * cs; };
    const auto centreX = [&](int panel, std::size_t c) { return cellX(panel, c) + cs / 2; };
    const auto centreY = [&](std::size_t c) { return cellY(c) + cs / 2; };
    const auto taskX = [&](double x) { return panelX[0] + (x - grid.origin().x()) / grid.cellSize() * cs; };
    const auto taskY = [&](double y) { return top + panelH - (y - grid.origin().y()) / grid.cellSize() * cs; };

    std::vector<std::uint32_t> visits(static_cast<std::size_t>(graph.idBound()), 0), cellVisits(grid.cellCount(), 0);
    for (VertexId v : result.trajectory) {
        ++visits[v];
        ++cellVisits[graph.cell(v)];
    }
    std::uint32_t most = 1;
    for (std::uint32_t c : cellVisits) most = std::max(most, c);

    // Panel cells.
    for (std::size_t c = 0; c < grid.cellCount(); ++c) {
        const bool any = !graph.group(c).empty();
        canvas.rect(cellX(0, c), cellY(c), cs, cs,
                    !any                ? palette::kNoVertex
                    : cellVisits[c] > 0 ? palette::visitTint(double(cellVisits[c]) / most)
                                        : palette::kFree);
        for (int e = 0; e < 2; ++e) {
            const VertexId v = graph.vertexAt(c, 0, e == 0 ? Elbow::Up : Elbow::Down);
            Color fill = palette::kNoVertex;
            if (v != kNoVertex) {
                const Eigen::VectorXd q = graph.configuration(v);
                if (options.collides && options.collides(q))
                    fill = palette::kBlocked;
                else if (visits[v] > 0)
                    fill = palette::visitTint(double(visits[v]) / most);
                else
                    fill = palette::kFree;
            }
            canvas.rect(cellX(1 + e, c), cellY(c), cs, cs, fill);
        }
    }
    for (int k = 0; k < 3; ++k) {
        for (int x = 0; x <= W; ++x)
            canvas.line(panelX[k] + x * cs, top, panelX[k] + x * cs, top + panelH, 0.5, palette::kGridLine);
        for (int y = 0; y <= H; ++y)
            canvas.line(panelX[k], top + y * cs, panelX[k] + panelW, top + y * cs, 0.5, palette::kGridLine);
    }

    // Discs, clipped to the task panel.
    cairo_t* cr = canvas.cr();
    cairo_save(cr);
    cairo_rectangle(cr, panelX[0], top, panelW, panelH);
    cairo_clip(cr);
    for (const Circle& d : options.discs)
        canvas.circle(taskX(d.centre.x()), taskY(d.centre.y()), d.radius / grid.cellSize() * cs, palette::kDisc);
    for (const Eigen::AlignedBox2d& b : options.footprints)
        canvas.rect(taskX(b.min().x()), taskY(b.max().y()), (b.max().x() - b.min().x()) / grid.cellSize() * cs,
                    (b.max().y() - b.min().y()) / grid.cellSize() * cs, palette::kDisc);
    cairo_restore(cr);

    // Paths: the task-space trace of the end effector, and each sheet's part of the trajectory.
    const std::size_t segments = result.trajectory.empty() ? 0 : result.trajectory.size() - 1;
    const double lw = std::max(1.5, cs * 0.12);
    for (std::size_t i = 0; i < segments; ++i) {
        const VertexId a = result.trajectory[i], b = result.trajectory[i + 1];
        const Color col = palette::pathColor(segments > 1 ? double(i) / (segments - 1) : 1.0);
        const std::size_t ca = graph.cell(a), cb = graph.cell(b);
        if (ca != cb) canvas.line(centreX(0, ca), centreY(ca), centreX(0, cb), centreY(cb), lw, col);
        const int sa = graph.elbow(a) == Elbow::Up ? 1 : 2, sb = graph.elbow(b) == Elbow::Up ? 1 : 2;
        if (sa == sb) {
            canvas.line(centreX(sa, ca), centreY(ca), centreX(sa, cb), centreY(cb), lw, col);
        } else {  // an elbow change: a diamond on both sheets
            for (int panel : {sa, sb}) {
                const double x = centreX(panel, ca), y = centreY(ca), r = cs * 0.35;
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

    // Failed attempts: a red bar between the cells (same sheet) or a red cross (elbow change).
    for (const Attempt& at : result.attempts) {
        if (at.ok || !graph.isVertex(at.from) || !graph.isVertex(at.to)) continue;
        const std::size_t ca = graph.cell(at.from), cb = graph.cell(at.to);
        const int panel = graph.elbow(at.from) == Elbow::Up ? 1 : 2;
        if (ca == cb) {
            const double x = centreX(panel, ca), y = centreY(ca), r = cs * 0.25;
            canvas.line(x - r, y - r, x + r, y + r, 2, palette::kClosed);
            canvas.line(x - r, y + r, x + r, y - r, 2, palette::kClosed);
        } else {
            const double mx = (centreX(panel, ca) + centreX(panel, cb)) / 2, my = (centreY(ca) + centreY(cb)) / 2;
            const double dx = centreX(panel, cb) - centreX(panel, ca), dy = centreY(cb) - centreY(ca);
            const double len = std::hypot(dx, dy), h = cs * 0.4;
            if (len > 0)
                canvas.line(mx - dy / len * h, my + dx / len * h, mx + dy / len * h, my - dx / len * h, 3,
                            palette::kClosed);
        }
    }

    // The arm at the start (solid) and at the end (dashed).
    const auto drawArm = [&](VertexId v, bool dashed) {
        const std::vector<Eigen::Vector2d> joints = graph.arm().jointPositions(graph.configuration(v));
        for (std::size_t i = 0; i + 1 < joints.size(); ++i)
            canvas.line(taskX(joints[i].x()), taskY(joints[i].y()), taskX(joints[i + 1].x()), taskY(joints[i + 1].y()),
                        std::max(2.0, cs * 0.2), dashed ? Color{0.1, 0.1, 0.1, 0.7} : palette::kStart, dashed);
        for (const Eigen::Vector2d& p : joints)
            canvas.circle(taskX(p.x()), taskY(p.y()), std::max(2.5, cs * 0.18), palette::kText);
    };
    if (!result.trajectory.empty()) {
        if (result.trajectory.size() > 1) drawArm(result.trajectory.back(), true);
        drawArm(result.trajectory.front(), false);
    }

    // Visit counts on the sheets, then start and goal markers.
    if (cs >= 14)
        for (VertexId v = 0; v < graph.idBound(); ++v)
            if (visits[v] > 0) {
                const int panel = graph.elbow(v) == Elbow::Up ? 1 : 2;
                canvas.text(cellX(panel, graph.cell(v)) + 1.5, cellY(graph.cell(v)) + 0.5, std::to_string(visits[v]),
                            cs * 0.38, palette::kCount, HAlign::Left, VAlign::Top);
            }
    const double r = std::max(3.0, cs * 0.32);
    if (options.goalCell) {
        const std::size_t g = *options.goalCell;
        canvas.rectOutline(cellX(0, g) + 1, cellY(g) + 1, cs - 2, cs - 2, 2.5, palette::kGoal);
        for (VertexId v : graph.group(g)) {
            const int panel = graph.elbow(v) == Elbow::Up ? 1 : 2;
            canvas.rect(centreX(panel, g) - r, centreY(g) - r, 2 * r, 2 * r, palette::kGoal);
        }
    }
    if (!result.trajectory.empty()) {
        const VertexId s = result.trajectory.front();
        const int panel = graph.elbow(s) == Elbow::Up ? 1 : 2;
        canvas.circle(centreX(panel, graph.cell(s)), centreY(graph.cell(s)), r, palette::kStart);
    }

    // Legend and caption.
    double lx = margin, ly = top + panelH + 12;
    const auto entry = [&](const std::string& label, auto swatch) {
        swatch(lx, ly);
        canvas.text(lx + 22, ly + 7, label, 11, palette::kText, HAlign::Left, VAlign::Middle);
        lx += 22 + canvas.textWidth(label, 11) + 14;
    };
    entry("no IK solution", [&](double x, double y) { canvas.rect(x, y, 16, 14, palette::kNoVertex); });
    entry("vertex in collision", [&](double x, double y) { canvas.rect(x, y, 16, 14, palette::kBlocked); });
    if (options.footprints.empty())
        entry("disc obstacle", [&](double x, double y) { canvas.circle(x + 8, y + 7, 7, palette::kDisc); });
    else
        entry("obstacle (bounding box)", [&](double x, double y) { canvas.rect(x + 1, y, 14, 14, palette::kDisc); });
    entry("visited (number = visits)", [&](double x, double y) { canvas.rect(x, y, 16, 14, palette::visitTint(0.6)); });
    entry("failed attempt", [&](double x, double y) { canvas.line(x + 8, y, x + 8, y + 14, 3, palette::kClosed); });
    lx = margin;
    ly += 20;
    entry("path (early -> late)", [&](double x, double y) {
        canvas.line(x, y + 7, x + 8, y + 7, 3, palette::pathColor(0));
        canvas.line(x + 8, y + 7, x + 16, y + 7, 3, palette::pathColor(1));
    });
    entry("elbow change", [&](double x, double y) { canvas.rect(x + 4, y + 3, 8, 8, palette::pathColor(0.5)); });
    entry("arm at start / end (dashed)",
          [&](double x, double y) { canvas.line(x, y + 7, x + 16, y + 7, 3, palette::kStart); });
    entry("start", [&](double x, double y) { canvas.circle(x + 8, y + 7, 6, palette::kStart); });
    entry("goal", [&](double x, double y) { canvas.rect(x + 2, y + 1, 12, 12, palette::kGoal); });
    std::string caption = options.caption;
    if (caption.empty()) {
        std::size_t cells = 0;
        for (std::uint32_t c : cellVisits) cells += c > 0 ? 1 : 0;
        caption = std::to_string(result.moves) + " moves, " + std::to_string(result.failedMoves) +
                  " failed attempts, " + std::to_string(cells) + " task cells visited";
        if (result.reached) caption += ", goal reached";
        if (result.unreachable && options.goalCell) caption += ", goal proved unreachable";
    }
    canvas.text(margin, ly + 24, caption, 12, palette::kText, HAlign::Left, VAlign::Top);
    canvas.finish();
}

}  // namespace sensorplan::viz
