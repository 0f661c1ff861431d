// --picture on plan and cover: every bundled scene draws, with the sensor-based planners and OMPL's,
// and a picture never exits 0 without writing nor loses the printed result.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/CliRunner.h"
#include "common/ParallelCases.h"
#include "common/PngHeader.h"

namespace {

using sensorplan::test::cliScratch;
using sensorplan::test::runCli;
namespace fs = std::filesystem;

/// True for a PNG file (signature, IHDR) of at least 300 x 200 px and 10 kB: a blank picture of that
/// size compresses to a few kB, every real one here is above 20 kB.
::testing::AssertionResult isPicture(const fs::path& path) {
    if (!fs::exists(path)) return ::testing::AssertionFailure() << path << " was not written";
    const sensorplan::testing::PngHeader h = sensorplan::testing::readPngHeader(path);
    if (!h.png) return ::testing::AssertionFailure() << path << " is not a PNG";
    if (h.width < 300 || h.height < 200 || h.bytes < 10000)
        return ::testing::AssertionFailure()
               << path << ": " << h.width << " x " << h.height << " px, " << h.bytes << " bytes";
    return ::testing::AssertionSuccess();
}

/// The bundled scenes by name: environments/*.yaml, and environments/arms/*.yaml (the URDF arms).
std::vector<std::string> bundledSceneNames(const fs::path& folder) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(folder))
        if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
    std::sort(out.begin(), out.end());
    return out;
}

/// Every planner `plan --planner` takes: the sensor-based ones, then OMPL's.
const std::vector<std::string> kPlanners = {"OSP", "PDFS",    "DFS",     "DStarLite", "RRT",    "RRTConnect",
                                            "PRM", "LazyPRM", "RRTstar", "EST",       "KPIECE1"};

// Setup: every bundled scene, planned with OSP and with RRTConnect (0.1 s, as every OMPL planner
// here: a path or an approximate one is drawn either way), and covered with OSP
// where that takes well under a second (the 4- and 5-joint horns and the 6-DOF cell take seconds);
// the URDF arm scenes (environments/arms) with RRTConnect (their OSP and PDFS pictures are drawn
// by ArmScenes; the pillar's proof of unreachability takes 12 s, docs/BENCHMARKS.md); and every
// planner on 2link-boxes: the sheet picture for the sensor-based planners, the task picture for
// OMPL's (the two ways a picture is drawn; every other arm draws the task picture, as OSP's and
// RRTConnect's runs on every scene show). Expect exit 0, the JSON result on stdout and a picture
// written for each.
GTEST_TEST(ScenePictures, EveryBundledSceneDrawsWithSensorBasedAndOmplPlanners) {
    const std::vector<std::string> scenes = bundledSceneNames(SENSORPLAN_DATA_DIR);
    const std::vector<std::string> arms = bundledSceneNames(fs::path(SENSORPLAN_DATA_DIR) / "arms");
    ASSERT_GE(scenes.size(), 11u);
    ASSERT_GE(arms.size(), 3u);
    struct Run {
        std::string scene, command, planner;
    };
    std::vector<Run> runs;
    for (const std::string& s : scenes) {
        runs.push_back({s, "plan", "OSP"});
        runs.push_back({s, "plan", "RRTConnect"});
        if (s != "horn-4" && s != "horn-5" && s != "workcell-6dof") runs.push_back({s, "cover", "OSP"});
    }
    for (const std::string& s : arms) runs.push_back({s, "plan", "RRTConnect"});
    for (const std::string& p : kPlanners)
        if (p != "OSP" && p != "RRTConnect") runs.push_back({"2link-boxes", "plan", p});
    std::atomic<int> drawn{0};
    sensorplan::testing::forEachCase(runs.size(), [&](std::size_t k) {
        const Run& r = runs[k];
        const fs::path png = cliScratch() / (r.scene + "-" + r.command + "-" + r.planner + ".png");
        std::vector<std::string> args = {r.command, "--scene", r.scene,     "--planner",
                                         r.planner, "--json",  "--picture", png.string()};
        const bool ompl = std::find(kPlanners.begin(), kPlanners.end(), r.planner) - kPlanners.begin() >= 4;
        if (ompl) args.insert(args.end(), {"--time", "0.1", "--seed", "1"});
        const auto run = runCli(args);
        ASSERT_EQ(run.exitCode, 0) << r.command << " " << r.scene << " " << r.planner << ": " << run.err;
        EXPECT_TRUE(nlohmann::json::accept(run.out)) << run.out;
        EXPECT_TRUE(isPicture(png)) << r.command << " " << r.scene << " " << r.planner;
        EXPECT_FALSE(fs::exists(png.string() + ".tmp")) << "written through " << png << ".tmp and renamed";
        ++drawn;
    });
    EXPECT_EQ(drawn.load(), static_cast<int>(runs.size()));
}

// Setup: a picture path with a bad extension, an empty output name (every command's output
// options), and a picture in a folder that does not exist. Expect the first two refused before
// anything runs (exit 2, nothing on stdout); the last to print the result first and then exit 2
// naming --picture and the path.
GTEST_TEST(ScenePictures, ABadPicturePathNeverPassesSilentlyNorLosesTheResult) {
    const auto jpg = runCli({"plan", "--scene", "2link-boxes", "--picture", (cliScratch() / "x.jpg").string()});
    EXPECT_EQ(jpg.exitCode, 2) << jpg.err;
    EXPECT_NE(jpg.err.find("--picture"), std::string::npos) << jpg.err;
    EXPECT_NE(jpg.err.find(".png or .svg"), std::string::npos) << jpg.err;
    EXPECT_TRUE(jpg.out.empty()) << jpg.out;
    // An explicit empty name is refused too (it would otherwise read as "no picture"): every output option.
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"plan", "--scene", "2link-boxes", "--picture", ""},
          {"cover", "--scene", "2link-boxes", "--viewer", ""},
          {"grid", "--map", "room-32-32-4", "--algorithm", "osp", "--start", "1,1", "--goal", "2,1", "--picture", ""},
          {"reproduce", "--figure", "7-1", "--csv", ""},
          {"demo", "--out", ""}}) {
        const auto empty = runCli(args);
        EXPECT_EQ(empty.exitCode, 2) << args.front() << ": " << empty.err;
        EXPECT_NE(empty.err.find("the file name is empty"), std::string::npos) << empty.err;
        EXPECT_TRUE(empty.out.empty()) << empty.out;
    }
    for (const char* planner : {"OSP", "RRTConnect"}) {
        const std::string missing = "/nonexistent-dir-sensorplan/run.png";
        const auto run = runCli(
            {"plan", "--scene", "3link-boxes", "--planner", planner, "--json", "--time", "0.3", "--picture", missing});
        EXPECT_EQ(run.exitCode, 2) << planner << ": " << run.err;
        EXPECT_NE(run.err.find("--picture"), std::string::npos) << run.err;
        EXPECT_NE(run.err.find(missing), std::string::npos) << run.err;
        const auto result = nlohmann::json::parse(run.out, nullptr, false);
        ASSERT_FALSE(result.is_discarded()) << planner << ": the result was lost: " << run.out;
        EXPECT_EQ(result.at("planner"), planner);
    }
}

}  // namespace
