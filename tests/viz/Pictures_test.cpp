// Plots and exploration pictures: PNG and SVG files that open, have the expected size, and clear
// errors for bad paths.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/ScratchDir.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/eval/ArmPicture.h"
#include "sensorplan/eval/DiscWorld.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/viz/GridPicture.h"
#include "sensorplan/viz/Plot.h"
#include "sensorplan/viz/SheetPicture.h"

namespace sensorplan::viz {
namespace {

namespace fs = std::filesystem;

/// This process's scratch folder (removed at exit).
const fs::path& tempDir() {
    static const sensorplan::testing::ScratchDir dir("viz-test");
    return dir.path();
}

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Width and height from a PNG's IHDR chunk; {0, 0} when the signature is wrong.
ImageSize pngSize(const fs::path& path) {
    const std::string b = readFile(path);
    if (b.size() < 24 || b.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || b.compare(12, 4, "IHDR") != 0) return {0, 0};
    const auto be32 = [&](std::size_t at) {
        return (static_cast<unsigned char>(b[at]) << 24) | (static_cast<unsigned char>(b[at + 1]) << 16) |
               (static_cast<unsigned char>(b[at + 2]) << 8) | static_cast<unsigned char>(b[at + 3]);
    };
    return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

template <class F>
std::string inputError(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

PlotSpec samplePlot() {
    PlotSpec p;
    p.title = "OSP vs P-DFS";
    p.xLabel = "OSP moves";
    p.yLabel = "P-DFS moves";
    p.diagonal = true;
    p.width = 500;
    p.height = 400;
    Series s;
    s.label = "one problem";
    s.x = {1, 5, 9, 20};
    s.y = {2, 5, 12, 18};
    p.series.push_back(s);
    Series l;
    l.kind = SeriesKind::Line;
    l.label = "line";
    l.x = {0, 10};
    l.y = {0, 15};
    p.series.push_back(l);
    return p;
}

TEST(Plot, PngHasSignatureAndSize) {
    const fs::path path = tempDir() / "plot.png";
    drawPlot(samplePlot(), path.string());
    const ImageSize size = pngSize(path);
    EXPECT_EQ(size.width, 500);
    EXPECT_EQ(size.height, 400);
}

TEST(Plot, SvgHasRootElementWithSize) {
    const fs::path path = tempDir() / "plot.svg";
    PlotSpec bars;
    bars.title = "bars";
    bars.xCategories = {"a", "b", "c"};
    bars.series.push_back({"one", SeriesKind::Bars, {0, 1, 2}, {3, -1, 2}, {0.2, 0.4, 0.8, 1}});
    bars.series.push_back({"two", SeriesKind::Bars, {0, 1, 2}, {1, 2, 4}, {0.8, 0.4, 0.2, 1}});
    bars.horizontalLines = {0.0};
    drawPlot(bars, path.string());
    const std::string svg = readFile(path);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("width=\"720pt\""), std::string::npos) << svg.substr(0, 300);
    EXPECT_NE(svg.find("height=\"540pt\""), std::string::npos);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(Plot, BadPathsNameThePath) {
    EXPECT_NE(inputError([] { drawPlot(samplePlot(), "plot.jpg"); }).find("plot.jpg"), std::string::npos);
    EXPECT_NE(inputError([] { drawPlot(samplePlot(), "noextension"); }).find("noextension"), std::string::npos);
    const std::string missing = "/nonexistent-dir-sensorplan/plot.png";
    EXPECT_NE(inputError([&] { drawPlot(samplePlot(), missing); }).find(missing), std::string::npos);
    const std::string missingSvg = "/nonexistent-dir-sensorplan/plot.svg";
    EXPECT_NE(inputError([&] { drawPlot(samplePlot(), missingSvg); }).find(missingSvg), std::string::npos);
    EXPECT_EQ(imageFormatOf("a/b.PNG"), ImageFormat::Png);
    EXPECT_EQ(imageFormatOf("x.svg"), ImageFormat::Svg);
}

TEST(Plot, NiceTicksCoverTheRange) {
    const std::vector<double> t = niceTicks(0, 10);
    ASSERT_FALSE(t.empty());
    EXPECT_EQ(t.front(), 0.0);
    EXPECT_EQ(t.back(), 10.0);
    EXPECT_EQ(t.size(), 6u);  // step 2
    const std::vector<double> u = niceTicks(-0.37, 1.2, 5);
    EXPECT_GE(u.front(), -0.37);
    EXPECT_LE(u.back(), 1.2);
    for (std::size_t i = 1; i < u.size(); ++i) EXPECT_NEAR(u[i] - u[i - 1], u[1] - u[0], 1e-9);
}

/// A 6 x 5 grid with a wall that forces a detour, explored by OSP with the attempts logged.
struct Explored {
    GridGraph grid{6, 5};
    SearchResult result;
    VertexId goal = 0;
    Explored() {
        for (int y = 0; y < 4; ++y) grid.cutEdge(grid.id(2, y), grid.id(3, y));
        grid.setBlocked(grid.id(4, 2));
        goal = grid.id(5, 0);
        GridSensor sensor(grid);
        GoalSet goals;
        goals.addGoal(goal);
        SearchOptions o;
        o.logAttempts = true;
        result = runOsp(grid, sensor, Problem::findGoal(grid.id(0, 0), goals), o);
    }
};

TEST(GridPicture, WritesPngOfTheExpectedSize) {
    const Explored e;
    ASSERT_TRUE(e.result.reached);
    ASSERT_GT(e.result.failedMoves, 0u);
    GridPictureOptions o;
    o.goals = {e.goal};
    o.title = "OSP around a wall";
    const fs::path path = tempDir() / "grid.png";
    drawGridExploration(e.grid, e.result, o, path.string());
    const ImageSize expected = gridPictureSize(e.grid, o);
    const ImageSize got = pngSize(path);
    EXPECT_EQ(got.width, expected.width);
    EXPECT_EQ(got.height, expected.height);
    EXPECT_GE(expected.width, 640);  // the legend's minimum
    // Larger grids grow with the cell size.
    GridGraph big(40, 30);
    const ImageSize bigSize = gridPictureSize(big, o);
    EXPECT_EQ(bigSize.width, 2 * 16 + 40 * 28);
    o.cellSize = 3;
    EXPECT_THROW(gridPictureSize(big, o), std::invalid_argument);
}

TEST(GridPicture, WritesSvg) {
    const Explored e;
    const fs::path path = tempDir() / "grid.svg";
    drawGridExploration(e.grid, e.result, {}, path.string());
    const std::string svg = readFile(path);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    const ImageSize expected = gridPictureSize(e.grid, {});
    EXPECT_NE(svg.find("width=\"" + std::to_string(expected.width) + "pt\""), std::string::npos);
}

TEST(GridPicture, BadInputGivesClearErrors) {
    const Explored e;
    const std::string gif = (tempDir() / "grid.gif").string();
    const std::string msg = inputError([&] { drawGridExploration(e.grid, e.result, {}, gif); });
    EXPECT_NE(msg.find(gif), std::string::npos) << msg;
    EXPECT_NE(msg.find(".png or .svg"), std::string::npos) << msg;
    EXPECT_FALSE(fs::exists(gif));
    const std::string unwritable = "/nonexistent-dir-sensorplan/grid.png";
    EXPECT_NE(inputError([&] { drawGridExploration(e.grid, e.result, {}, unwritable); }).find(unwritable),
              std::string::npos);
    SearchResult bad = e.result;
    bad.trajectory.push_back(999);
    EXPECT_THROW(drawGridExploration(e.grid, bad, {}, (tempDir() / "bad.png").string()), std::invalid_argument);
    GridPictureOptions badGoal;
    badGoal.goals = {30};
    EXPECT_THROW(drawGridExploration(e.grid, e.result, badGoal, (tempDir() / "bad.png").string()),
                 std::invalid_argument);
}

TEST(SheetPicture, DrawsTwoLinkExplorations) {
    const eval::ArmWorldSpec spec;
    const PlanarArm arm = eval::thesisArm(spec);
    const SheetGraph graph(eval::thesisTaskGrid(spec), arm);
    const eval::DiscWorld world(arm, {{Eigen::Vector2d(6.5, 1.0), 1.2}});
    SheetPictureOptions o = eval::discPictureOptions(world);
    eval::SheetDiscSensor sensor(graph, world);
    VertexId start = 0;
    while (!sensor.free(start)) ++start;
    o.goalCell = graph.grid().index(10, 17);  // task point (0.5, 7.5)
    ASSERT_FALSE(graph.group(*o.goalCell).empty());
    SearchOptions so;
    so.logAttempts = true;
    const SearchResult r =
        runPdfs(graph, sensor, Problem::findGoal(start, GoalSet::fromGroups({graph.group(*o.goalCell)})), so);
    EXPECT_GT(r.moves, 0u);
    const fs::path png = tempDir() / "sheets.png", svg = tempDir() / "sheets.svg";
    drawSheetExploration(graph, r, o, png.string());
    drawSheetExploration(graph, r, o, svg.string());
    const ImageSize size = pngSize(png);
    EXPECT_GE(size.width, 3 * 20 * 16);
    EXPECT_GT(size.height, 20 * 16);
    EXPECT_NE(readFile(svg).find("<svg"), std::string::npos);
    const std::string bmp = (tempDir() / "sheets.bmp").string();
    EXPECT_NE(inputError([&] { drawSheetExploration(graph, r, o, bmp); }).find(bmp), std::string::npos);
    // A 3-link arm's graph has 16 sheets: refused.
    const PlanarArm arm3({4.0, 3.0, 2.0});
    const SheetGraph graph3(TaskGrid::centredOn(Eigen::Vector2d::Zero(), 6, 6, 3.0), arm3);
    EXPECT_THROW(drawSheetExploration(graph3, SearchResult{}, {}, png.string()), std::invalid_argument);
}

}  // namespace
}  // namespace sensorplan::viz
