// The task-space picture: written as PNG or SVG, every mark it is given drawn (pixels of its colour
// appear, read back with cairo), and clear errors for bad inputs.
#include "sensorplan/viz/TaskPicture.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "common/ScratchDir.h"
#include "sensorplan/core/Error.h"

namespace sensorplan::viz {
namespace {

namespace fs = std::filesystem;

const fs::path& tempDir() {
    static const sensorplan::testing::ScratchDir dir("task-picture-test");
    return dir.path();
}

/// Pixels of a PNG whose colour is within @p tol of (r, g, b) in each 0..255 channel.
std::size_t pixelsNear(const fs::path& png, int r, int g, int b, int tol = 6) {
    cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
    EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << png;
    std::size_t n = 0;
    if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
        cairo_surface_flush(s);
        const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
        const int stride = cairo_image_surface_get_stride(s);
        const unsigned char* data = cairo_image_surface_get_data(s);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const auto* px = data + y * stride + 4 * x;  // ARGB32, little endian: B G R A
                if (std::abs(px[2] - r) <= tol && std::abs(px[1] - g) <= tol && std::abs(px[0] - b) <= tol) ++n;
            }
    }
    cairo_surface_destroy(s);
    return n;
}

/// A 10 x 10 grid of 1 m cells at the origin: a square obstacle (3..5, 6..8, over cells not cleaned), a two-link pose,
/// a tool path, a failed move and half the cells cleaned.
TaskPicture sample() {
    TaskPicture p;
    p.title = "sample";
    p.caption = "a caption";
    p.cols = p.rows = 10;
    p.visits.assign(100, 0);
    for (std::size_t c = 0; c < 50; ++c) p.visits[c] = 1 + static_cast<std::uint32_t>(c % 3);
    p.mapped.assign(100, 1);
    p.mapped[99] = 0;
    const Eigen::Vector2d a(3, 6), b(5, 6), c(5, 8), d(3, 8);
    p.obstacleEdges = {{{a, b}, 0}, {{b, c}, 0}, {{c, d}, 0}, {{d, a}, 0}};
    p.poses.push_back(
        {{Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(2, 8), Eigen::Vector2d(8, 8)}, TaskPicture::Pose::Kind::Start});
    p.toolPath = {Eigen::Vector2d(8, 8), Eigen::Vector2d(8, 1)};
    p.failed = {Eigen::Vector2d(7, 5)};
    p.goalCell = 9;
    return p;
}

// Setup: the sample, then the same without its obstacle and failed move. Expect a PNG with pixels
// of the obstacle's fill (kObstacle over white), the failed-move red and the start green; and none of
// the first two once they are gone.
GTEST_TEST(TaskPicture, DrawsEveryMarkItIsGiven) {
    const fs::path full = tempDir() / "full.png", bare = tempDir() / "bare.png";
    drawTaskPicture(sample(), full.string());
    TaskPicture p = sample();
    p.obstacleEdges.clear();
    p.failed.clear();
    drawTaskPicture(p, bare.string());
    // kObstacle (0.45, 0.30, 0.22) at alpha 0.7 over white: 0.3 + 0.7 c.
    const int or_ = static_cast<int>(std::lround(255 * (0.3 + 0.7 * 0.45)));
    const int og = static_cast<int>(std::lround(255 * (0.3 + 0.7 * 0.30)));
    const int ob = static_cast<int>(std::lround(255 * (0.3 + 0.7 * 0.22)));
    EXPECT_GT(pixelsNear(full, or_, og, ob), 1000u);  // about (2 m * 64 px/m)^2 of fill
    EXPECT_EQ(pixelsNear(bare, or_, og, ob), 0u);
    EXPECT_GT(pixelsNear(full, 217, 26, 26), 20u);  // kClosed (0.85, 0.10, 0.10)
    EXPECT_EQ(pixelsNear(bare, 217, 26, 26), 0u);
    EXPECT_GT(pixelsNear(bare, 26, 153, 51), 50u);  // kStart (0.10, 0.60, 0.20)
    const fs::path svg = tempDir() / "full.svg";
    drawTaskPicture(sample(), svg.string());
    EXPECT_GT(fs::file_size(svg), 1000u);
}

// Setup: the sample, and the sample with a written start (a pose in the grid's empty lower right)
// and the motion from it to the Start pose. Expect more of the start's green (kStart) where they
// are drawn.
GTEST_TEST(TaskPicture, DrawsTheWrittenStartAndItsMotionToTheStartPose) {
    const fs::path plain = tempDir() / "plain.png", written = tempDir() / "written.png";
    drawTaskPicture(sample(), plain.string());
    TaskPicture p = sample();
    p.poses.push_back(
        {{Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(6, 2), Eigen::Vector2d(9, 3)}, TaskPicture::Pose::Kind::Written});
    p.startMotion = {Eigen::Vector2d(9, 3), Eigen::Vector2d(9.5, 6), Eigen::Vector2d(8, 8)};
    drawTaskPicture(p, written.string());
    EXPECT_GT(pixelsNear(written, 26, 153, 51), pixelsNear(plain, 26, 153, 51) + 100);
}

// Setup: the sample's grid, no cells tinted, a tool path through 6,000 random points and 3,000
// failed moves at one point (a long run), against the first 4,000 of the same points (drawn as a
// path). Expect the long run drawn as densities: none of the path's late colour, which only its
// segments have (the tangle of 4,000 has it all over), and the failures' one busy square solid red.
GTEST_TEST(TaskPicture, ALongRunIsDrawnAsDensitiesNotATangle) {
    TaskPicture tangle = sample();
    tangle.visits.clear();
    tangle.mapped.clear();
    tangle.failed.clear();
    tangle.toolPath.clear();
    std::uint32_t x = 12345;  // a fixed linear congruential sequence: the same picture every run
    const auto next = [&x] {
        x = x * 1664525u + 1013904223u;
        return 10.0 * static_cast<double>(x >> 8) / static_cast<double>(1u << 24);
    };
    for (int i = 0; i < 6000; ++i) {
        const double px = next(), py = next();
        tangle.toolPath.emplace_back(px, py);
    }
    TaskPicture dense = tangle;
    tangle.toolPath.resize(4000);
    dense.failed.assign(3000, Eigen::Vector2d(7.3, 5.3));
    const fs::path lines = tempDir() / "tangle.png", density = tempDir() / "density.png";
    drawTaskPicture(tangle, lines.string());
    drawTaskPicture(dense, density.string());
    // The path's late colour, pathColor(1) = (0.2, 0.1, 0.5) at alpha 0.9 over white: only segments have it.
    const int lr = static_cast<int>(std::lround(255 * (0.1 + 0.9 * 0.2)));
    const int lg = static_cast<int>(std::lround(255 * (0.1 + 0.9 * 0.1)));
    const int lb = static_cast<int>(std::lround(255 * (0.1 + 0.9 * 0.5)));
    EXPECT_GT(pixelsNear(lines, lr, lg, lb), 1000u);
    EXPECT_EQ(pixelsNear(density, lr, lg, lb), 0u) << "the long run is still drawn as a tangle of segments";
    EXPECT_GE(pixelsNear(density, 217, 26, 26, 2), 16u);  // the failures' square, kClosed at full strength
}

GTEST_TEST(TaskPicture, BadInputsAreRefused) {
    const std::string png = (tempDir() / "bad.png").string();
    TaskPicture p = sample();
    p.visits.resize(7);
    EXPECT_THROW(drawTaskPicture(p, png), std::invalid_argument);
    p = sample();
    p.mapped.resize(101);
    EXPECT_THROW(drawTaskPicture(p, png), std::invalid_argument);
    p = sample();
    p.goalCell = 100;
    EXPECT_THROW(drawTaskPicture(p, png), std::invalid_argument);
    p = sample();
    p.cols = 0;
    EXPECT_THROW(drawTaskPicture(p, png), std::invalid_argument);
    p = sample();
    p.cellSize = std::nan("");
    EXPECT_THROW(drawTaskPicture(p, png), std::invalid_argument);
    EXPECT_THROW(drawTaskPicture(sample(), (tempDir() / "x.jpg").string()), InputError);
    EXPECT_THROW(drawTaskPicture(sample(), "/nonexistent-dir-sensorplan/x.png"), InputError);
}

}  // namespace
}  // namespace sensorplan::viz
