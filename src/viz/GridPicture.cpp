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
    const double titleW =
        options.title.empty() ? 0.0 : Canvas::measureText(options.title, 15, Weight::Bold) + 2 * l.margin;
    l.width = static_cast<int>(std::ceil(std::max({2 * l.margin + W * l.cs, options.legend ? 640.0 : 0.0, titleW})));
    l.height = static_cast<int>(std::ceil(l.titleH + l.margin + H * l.cs + l.legendH + l.captionH + l.margin / 2));
    return l;
}

}  // namespace

ImageSize gridPictureSize(const GridGraph& grid, const GridPictureOptions& options) {
    const Layout l = layout(grid, options);
    return {l.width, l.height};
}

namespace {

/// Draws one grid run onto a canvas: the cell geometry shared by every layer of the picture.
class GridPainter {
  public:
    GridPainter(Canvas& canvas, const GridGraph& grid, const Layout& l)
        : canvas_(canvas),
          grid_(grid),
          cs_(l.cs),
          ox_((l.width - grid.width() * l.cs) / 2.0),
          oy_(l.titleH + l.margin) {}

    double cx(VertexId v) const { return ox_ + (grid_.x(v) + 0.5) * cs_; }
    double cy(VertexId v) const { return oy_ + (grid_.y(v) + 0.5) * cs_; }
    /// The y just below the grid.
    double bottom() const { return oy_ + grid_.height() * cs_; }

    /// Free, blocked and visited cells (tinted by visit count), and the grid lines.
    void cells(const std::vector<std::uint32_t>& visits) {
        std::uint32_t most = 1;
        for (std::uint32_t c : visits) most = std::max(most, c);
        const int W = grid_.width(), H = grid_.height();
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const VertexId v = grid_.id(x, y);
                Color fill = palette::kFree;
                if (grid_.blocked(v))
                    fill = palette::kBlocked;
                else if (visits[v] > 0)
                    fill = palette::visitTint(static_cast<double>(visits[v]) / most);
                canvas_.rect(ox_ + x * cs_, oy_ + y * cs_, cs_, cs_, fill);
            }
        for (int x = 0; x <= W; ++x)
            canvas_.line(ox_ + x * cs_, oy_, ox_ + x * cs_, oy_ + H * cs_, 0.6, palette::kGridLine);
        for (int y = 0; y <= H; ++y)
            canvas_.line(ox_, oy_ + y * cs_, ox_ + W * cs_, oy_ + y * cs_, 0.6, palette::kGridLine);
    }

    /// The true cut edges, then the edges the run found closed (its failed attempts).
    void edges(const SearchResult& result) {
        const double barW = std::max(2.0, cs_ * 0.16);
        const int W = grid_.width(), H = grid_.height();
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const VertexId v = grid_.id(x, y);
                if (x + 1 < W && grid_.cut(v, grid_.id(x + 1, y))) boundary(v, grid_.id(x + 1, y), barW, palette::kCut);
                if (y + 1 < H && grid_.cut(v, grid_.id(x, y + 1))) boundary(v, grid_.id(x, y + 1), barW, palette::kCut);
            }
        for (const Attempt& a : result.attempts)
            if (!a.ok && grid_.isVertex(a.from) && grid_.isVertex(a.to))
                boundary(a.from, a.to, barW * 1.1, palette::kClosed);
    }

    /// The path, light (early) to dark (late), with arrowheads when @p arrows.
    void path(const std::vector<VertexId>& trajectory, bool arrows) {
        const std::size_t segments = trajectory.size() > 0 ? trajectory.size() - 1 : 0;
        const std::size_t arrowEvery = std::max<std::size_t>(1, segments / 150);
        for (std::size_t i = 0; i < segments; ++i) {
            const VertexId a = trajectory[i], b = trajectory[i + 1];
            const double t = segments > 1 ? static_cast<double>(i) / (segments - 1) : 1.0;
            const Color c = palette::pathColor(t);
            canvas_.line(cx(a), cy(a), cx(b), cy(b), std::max(1.5, cs_ * 0.09), c);
            if (arrows && i % arrowEvery == 0)
                canvas_.arrowHead((cx(a) + cx(b)) / 2, (cy(a) + cy(b)) / 2, cx(b) - cx(a), cy(b) - cy(a),
                                  std::max(5.0, cs_ * 0.32), c);
        }
    }

    /// Visit counts as numbers in the cells, when the cells are large enough to hold them.
    void visitCounts(const std::vector<std::uint32_t>& visits) {
        if (cs_ < 14) return;
        for (VertexId v = 0; v < grid_.idBound(); ++v)
            if (visits[v] > 0)
                canvas_.text(ox_ + grid_.x(v) * cs_ + 2, oy_ + grid_.y(v) * cs_ + 1, std::to_string(visits[v]),
                             cs_ * 0.3, palette::kCount, HAlign::Left, VAlign::Top);
    }

    /// The goals (squares) and the start (a disc, @p start kNoVertex: none).
    void endpoints(const std::vector<VertexId>& goals, VertexId start) {
        const double r = std::max(3.5, cs_ * 0.3);
        for (VertexId g : goals) {
            canvas_.rect(cx(g) - r, cy(g) - r, 2 * r, 2 * r, palette::kGoal);
            if (cs_ >= 14)
                canvas_.text(cx(g), cy(g), "G", r * 1.2, {1, 1, 1, 1}, HAlign::Center, VAlign::Middle, Weight::Bold);
        }
        if (start == kNoVertex) return;
        canvas_.circle(cx(start), cy(start), r, palette::kStart);
        if (cs_ >= 14)
            canvas_.text(cx(start), cy(start), "S", r * 1.2, {1, 1, 1, 1}, HAlign::Center, VAlign::Middle,
                         Weight::Bold);
    }

  private:
    /// A bar on the boundary between two adjacent cells.
    void boundary(VertexId u, VertexId v, double lineWidth, const Color& c) {
        const int ux = grid_.x(u), uy = grid_.y(u), vx = grid_.x(v), vy = grid_.y(v);
        if (std::abs(ux - vx) + std::abs(uy - vy) != 1) return;
        if (ux != vx) {
            const double x = ox_ + std::max(ux, vx) * cs_;
            canvas_.line(x, oy_ + uy * cs_ + cs_ * 0.1, x, oy_ + (uy + 1) * cs_ - cs_ * 0.1, lineWidth, c);
        } else {
            const double y = oy_ + std::max(uy, vy) * cs_;
            canvas_.line(ox_ + ux * cs_ + cs_ * 0.1, y, ox_ + (ux + 1) * cs_ - cs_ * 0.1, y, lineWidth, c);
        }
    }

    Canvas& canvas_;
    const GridGraph& grid_;
    double cs_, ox_, oy_;
};

/// The legend's two rows, starting at @p ly. @return the y below them.
double drawLegend(Canvas& canvas, double margin, double ly) {
    double lx = margin;
    const auto entry = [&](const std::string& label, auto swatch) {
        swatch(lx, ly);
        canvas.text(lx + 22, ly + 7, label, 11, palette::kText, HAlign::Left, VAlign::Middle);
        lx += 22 + canvas.textWidth(label, 11) + 16;
    };
    entry("blocked", [&](double x, double y) { canvas.rect(x, y, 16, 14, palette::kBlocked); });
    entry("cut edge", [&](double x, double y) { canvas.line(x + 8, y, x + 8, y + 14, 4, palette::kCut); });
    entry("closed edge found", [&](double x, double y) { canvas.line(x + 8, y, x + 8, y + 14, 4, palette::kClosed); });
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
    return ly + 26;
}

/// The caption under the picture: the options' own, else the run's counts.
std::string captionOf(const SearchResult& result, const GridPictureOptions& options) {
    if (!options.caption.empty()) return options.caption;
    std::string caption = std::to_string(result.moves) + " moves, " + std::to_string(result.failedMoves) +
                          " failed attempts, " + std::to_string(result.covered) + " cells visited";
    if (result.reached) caption += ", goal reached";
    if (result.unreachable) caption += ", goal proved unreachable";
    if (result.failedMoves > 0 && result.attempts.empty()) caption += " (closed edges not logged)";
    return caption;
}

void checkCells(const GridGraph& grid, const SearchResult& result, const GridPictureOptions& options) {
    for (VertexId v : result.trajectory)
        if (!grid.isVertex(v))
            throw std::invalid_argument("drawGridExploration: trajectory vertex " + std::to_string(v) +
                                        " is not a cell of the " + std::to_string(grid.width()) + " x " +
                                        std::to_string(grid.height()) + " grid");
    for (VertexId v : options.goals)
        if (!grid.isVertex(v))
            throw std::invalid_argument("drawGridExploration: goal " + std::to_string(v) +
                                        " is not a cell of the grid");
}

}  // namespace

void drawGridExploration(const GridGraph& grid, const SearchResult& result, const GridPictureOptions& options,
                         const std::string& path) {
    imageFormatOf(path);  // the extension is checked before anything else
    const Layout l = layout(grid, options);
    checkCells(grid, result, options);
    Canvas canvas(path, l.width, l.height);
    canvas.fillBackground(palette::kBackground);
    if (!options.title.empty())
        canvas.text(l.width / 2.0, 10, options.title, 15, palette::kText, HAlign::Center, VAlign::Top, Weight::Bold);

    std::vector<std::uint32_t> visits(static_cast<std::size_t>(grid.idBound()), 0);
    for (VertexId v : result.trajectory) ++visits[v];
    GridPainter painter(canvas, grid, l);
    painter.cells(visits);
    painter.edges(result);
    painter.path(result.trajectory, options.arrows);
    if (options.visitCounts) painter.visitCounts(visits);
    painter.endpoints(options.goals, result.trajectory.empty() ? kNoVertex : result.trajectory.front());

    const double below = painter.bottom() + 10;
    const double ly = options.legend ? drawLegend(canvas, l.margin, below) : below + 4;
    canvas.text(l.margin, ly, captionOf(result, options), 12, palette::kText, HAlign::Left, VAlign::Top);
    canvas.finish();
}

}  // namespace sensorplan::viz
