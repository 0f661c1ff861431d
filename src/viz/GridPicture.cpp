#include "sensorplan/viz/GridPicture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Canvas.h"
#include "Palette.h"

namespace sensorplan::viz {

namespace {

struct Layout {
    double cs, margin, titleH, legendH, captionH;
    int width, height;
};

Layout layout(const GridGraph& grid, const GridPictureOptions& options) {
    if (options.cellSize < 4)
        throw std::invalid_argument("drawGridExploration: cellSize " + std::to_string(options.cellSize) + " < 4");
    Layout l;
    const int W = grid.width(), H = grid.height();
    l.cs = std::min<double>(options.cellSize, std::max(4.0, 2400.0 / std::max(W, H)));
    l.margin = 16;
    l.titleH = options.title.empty() ? 0 : 30;
    l.legendH = options.legend ? 46 : 0;
    l.captionH = 26;
    const double titleW = options.title.empty() ? 0.0 : Canvas::measureText(options.title, 15, true) + 2 * l.margin;
    l.width = static_cast<int>(std::ceil(std::max({2 * l.margin + W * l.cs, options.legend ? 640.0 : 0.0, titleW})));
    l.height = static_cast<int>(std::ceil(l.titleH + l.margin + H * l.cs + l.legendH + l.captionH + l.margin / 2));
    return l;
}

}  // namespace

ImageSize gridPictureSize(const GridGraph& grid, const GridPictureOptions& options) {
    const Layout l = layout(grid, options);
    return {l.width, l.height};
}

void drawGridExploration(const GridGraph& grid, const SearchResult& result, const GridPictureOptions& options,
                         const std::string& path) {
    imageFormatOf(path);  // the extension is checked before anything else
    const Layout l = layout(grid, options);
    for (VertexId v : result.trajectory)
        if (!grid.isVertex(v))
            throw std::invalid_argument("drawGridExploration: trajectory vertex " + std::to_string(v) +
                                        " is not a cell of the " + std::to_string(grid.width()) + " x " +
                                        std::to_string(grid.height()) + " grid");
    for (VertexId v : options.goals)
        if (!grid.isVertex(v))
            throw std::invalid_argument("drawGridExploration: goal " + std::to_string(v) +
                                        " is not a cell of the grid");

    const int W = grid.width(), H = grid.height();
    const double cs = l.cs, margin = l.margin, titleH = l.titleH;
    const int width = l.width, height = l.height;
    const double ox = (width - W * cs) / 2.0, oy = titleH + margin;
    Canvas canvas(path, width, height);
    canvas.fillBackground(palette::kBackground);
    if (!options.title.empty())
        canvas.text(width / 2.0, 10, options.title, 15, palette::kText, HAlign::Center, VAlign::Top, true);

    std::vector<std::uint32_t> visits(static_cast<std::size_t>(grid.idBound()), 0);
    for (VertexId v : result.trajectory) ++visits[v];
    std::uint32_t most = 1;
    for (std::uint32_t c : visits) most = std::max(most, c);

    const auto cx = [&](VertexId v) { return ox + (grid.x(v) + 0.5) * cs; };
    const auto cy = [&](VertexId v) { return oy + (grid.y(v) + 0.5) * cs; };

    // Cells.
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const VertexId v = grid.id(x, y);
            Color fill = palette::kFree;
            if (grid.blocked(v))
                fill = palette::kBlocked;
            else if (visits[v] > 0)
                fill = palette::visitTint(static_cast<double>(visits[v]) / most);
            canvas.rect(ox + x * cs, oy + y * cs, cs, cs, fill);
        }
    for (int x = 0; x <= W; ++x) canvas.line(ox + x * cs, oy, ox + x * cs, oy + H * cs, 0.6, palette::kGridLine);
    for (int y = 0; y <= H; ++y) canvas.line(ox, oy + y * cs, ox + W * cs, oy + y * cs, 0.6, palette::kGridLine);

    // A bar on the boundary between two adjacent cells.
    const auto boundary = [&](VertexId u, VertexId v, double lineWidth, const Color& c) {
        const int ux = grid.x(u), uy = grid.y(u), vx = grid.x(v), vy = grid.y(v);
        if (std::abs(ux - vx) + std::abs(uy - vy) != 1) return;
        if (ux != vx) {
            const double x = ox + std::max(ux, vx) * cs;
            canvas.line(x, oy + uy * cs + cs * 0.1, x, oy + (uy + 1) * cs - cs * 0.1, lineWidth, c);
        } else {
            const double y = oy + std::max(uy, vy) * cs;
            canvas.line(ox + ux * cs + cs * 0.1, y, ox + (ux + 1) * cs - cs * 0.1, y, lineWidth, c);
        }
    };
    const double barW = std::max(2.0, cs * 0.16);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const VertexId v = grid.id(x, y);
            if (x + 1 < W && grid.cut(v, grid.id(x + 1, y))) boundary(v, grid.id(x + 1, y), barW, palette::kCut);
            if (y + 1 < H && grid.cut(v, grid.id(x, y + 1))) boundary(v, grid.id(x, y + 1), barW, palette::kCut);
        }
    for (const Attempt& a : result.attempts)
        if (!a.ok && grid.isVertex(a.from) && grid.isVertex(a.to)) boundary(a.from, a.to, barW * 1.1, palette::kClosed);

    // The path, light (early) to dark (late), with arrowheads.
    const std::size_t segments = result.trajectory.size() > 0 ? result.trajectory.size() - 1 : 0;
    const std::size_t arrowEvery = std::max<std::size_t>(1, segments / 150);
    for (std::size_t i = 0; i < segments; ++i) {
        const VertexId a = result.trajectory[i], b = result.trajectory[i + 1];
        const double t = segments > 1 ? static_cast<double>(i) / (segments - 1) : 1.0;
        const Color c = palette::pathColor(t);
        canvas.line(cx(a), cy(a), cx(b), cy(b), std::max(1.5, cs * 0.09), c);
        if (options.arrows && i % arrowEvery == 0)
            canvas.arrowHead((cx(a) + cx(b)) / 2, (cy(a) + cy(b)) / 2, cx(b) - cx(a), cy(b) - cy(a),
                             std::max(5.0, cs * 0.32), c);
    }

    // Visit counts.
    if (options.visitCounts && cs >= 14)
        for (VertexId v = 0; v < grid.idBound(); ++v)
            if (visits[v] > 0)
                canvas.text(ox + grid.x(v) * cs + 2, oy + grid.y(v) * cs + 1, std::to_string(visits[v]), cs * 0.3,
                            palette::kCount, HAlign::Left, VAlign::Top);

    // Start and goals.
    const double r = std::max(3.5, cs * 0.3);
    for (VertexId g : options.goals) {
        canvas.rect(cx(g) - r, cy(g) - r, 2 * r, 2 * r, palette::kGoal);
        if (cs >= 14) canvas.text(cx(g), cy(g), "G", r * 1.2, {1, 1, 1, 1}, HAlign::Center, VAlign::Middle, true);
    }
    if (!result.trajectory.empty()) {
        const VertexId s = result.trajectory.front();
        canvas.circle(cx(s), cy(s), r, palette::kStart);
        if (cs >= 14) canvas.text(cx(s), cy(s), "S", r * 1.2, {1, 1, 1, 1}, HAlign::Center, VAlign::Middle, true);
    }

    // Legend.
    double ly = oy + H * cs + 10;
    if (options.legend) {
        double lx = margin;
        const auto entry = [&](const std::string& label, auto swatch) {
            swatch(lx, ly);
            canvas.text(lx + 22, ly + 7, label, 11, palette::kText, HAlign::Left, VAlign::Middle);
            lx += 22 + canvas.textWidth(label, 11) + 16;
        };
        entry("blocked", [&](double x, double y) { canvas.rect(x, y, 16, 14, palette::kBlocked); });
        entry("cut edge", [&](double x, double y) { canvas.line(x + 8, y, x + 8, y + 14, 4, palette::kCut); });
        entry("closed edge found",
              [&](double x, double y) { canvas.line(x + 8, y, x + 8, y + 14, 4, palette::kClosed); });
        entry("path (early -> late)", [&](double x, double y) {
            canvas.line(x, y + 7, x + 8, y + 7, 3, palette::pathColor(0));
            canvas.line(x + 8, y + 7, x + 16, y + 7, 3, palette::pathColor(1));
        });
        lx = margin;
        ly += 20;
        entry("visited (darker = more visits; number = visit count)",
              [&](double x, double y) { canvas.rect(x, y, 16, 14, palette::visitTint(0.6)); });
        entry("start", [&](double x, double y) { canvas.circle(x + 8, y + 7, 6, palette::kStart); });
        entry("goal", [&](double x, double y) { canvas.rect(x + 2, y + 1, 12, 12, palette::kGoal); });
        ly += 26;
    } else {
        ly += 4;
    }
    std::string caption = options.caption;
    if (caption.empty()) {
        caption = std::to_string(result.moves) + " moves, " + std::to_string(result.failedMoves) +
                  " failed attempts, " + std::to_string(result.covered) + " cells visited";
        if (result.reached) caption += ", goal reached";
        if (result.unreachable) caption += ", goal proved unreachable";
        if (result.failedMoves > 0 && result.attempts.empty()) caption += " (closed edges not logged)";
    }
    canvas.text(margin, ly, caption, 12, palette::kText, HAlign::Left, VAlign::Top);
    canvas.finish();
}

}  // namespace sensorplan::viz
