/// `sensorplan demo`: runs every algorithm on the bundled room map and prints one table; finds
/// environments/ next to the executable or through SENSORPLAN_DATA.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/CliRunner.h"

namespace {

using sensorplan::test::CliRun;
using sensorplan::test::cliScratch;
using sensorplan::test::runCli;

GTEST_TEST(CliDemo, PrintsOneComparisonTable) {
    const std::string out = (cliScratch() / "demo-table").string();
    const CliRun r = runCli({"demo", "--out", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    for (const char* word : {"room-32-32-4.map", "moves", "failed", "marks", "seconds", "covered"})
        EXPECT_NE(r.out.find(word), std::string::npos) << word << "\n" << r.out;
    // one row per algorithm; the find-goal rows reach the goal, the coverage rows cover everything
    for (const char* row :
         {"\nosp ", "\npdfs ", "\ndfs ", "\ncover-osp ", "\ncover-pdfs ", "\ncover-pdfs-forget ", "\ncell-closing "}) {
        const std::size_t at = r.out.find(row);
        ASSERT_NE(at, std::string::npos) << row << "\n" << r.out;
        const std::string line = r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
        const bool findGoal = line.find("find-goal") != std::string::npos;
        EXPECT_NE(line.find(findGoal ? "reached" : "covered all"), std::string::npos) << line;
    }
    // The arm part: the default scene, cover-goal with OSP and PDFS, find-goal with OSP, PDFS,
    // RRTConnect and PRM, in one table; every cover row cleans everything the oracle says is reachable.
    EXPECT_NE(r.out.find("2link-boxes"), std::string::npos) << r.out;
    for (const char* row : {"\nOSP         cover-goal covered all", "\nPDFS        cover-goal covered all",
                            "\nOSP         find-goal  reached", "\nPDFS        find-goal  reached",
                            "\nRRTConnect  find-goal", "\nPRM         find-goal"})
        EXPECT_NE(r.out.find(row), std::string::npos) << row << "\n" << r.out;
    // It says where its output went, and the files are there.
    namespace fs = std::filesystem;
    EXPECT_NE(r.out.find("Output: "), std::string::npos);
    EXPECT_TRUE(fs::exists(fs::path(out) / "demo.json"));
    EXPECT_TRUE(fs::exists(fs::path(out) / "arm-cover-goal-osp.png"));
    EXPECT_TRUE(fs::exists(fs::path(out) / "grid-pdfs.png"));
}

// Setup: demo on a user's URDF scene without a description (tests/data/urdf/planar3.yaml). Expect the
// arm part to go from its title straight to what the arm knows: it printed a line of three blanks.
GTEST_TEST(CliDemo, ASceneWithoutADescriptionPrintsNoBlankLine) {
    const std::string out = (cliScratch() / "demo-undescribed").string();
    const std::string scene = std::string(SENSORPLAN_SOURCE_DIR) + "/tests/data/urdf/planar3.yaml";
    const CliRun r = runCli({"demo", "--scene", scene, "--out", out, "--time", "0.2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("1. Arm: urdf-planar3 (" + scene + ")\n   The arm knows nothing"), std::string::npos) << r.out;
}

GTEST_TEST(CliDemo, DataDirectoryFromTheEnvironment) {
    // A data folder copy: the demo must read its map from there.
    namespace fs = std::filesystem;
    const fs::path data = cliScratch() / "data";
    fs::create_directories(data / "maps");
    fs::copy_file(fs::path(SENSORPLAN_DATA_DIR) / "maps" / "room-32-32-4.map", data / "maps" / "room-32-32-4.map",
                  fs::copy_options::overwrite_existing);
    fs::copy_file(fs::path(SENSORPLAN_DATA_DIR) / "2link-boxes.yaml", data / "2link-boxes.yaml",
                  fs::copy_options::overwrite_existing);
    fs::copy(fs::path(SENSORPLAN_DATA_DIR) / "meshes", data / "meshes",
             fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    const std::string out = (cliScratch() / "demo-env").string();
    const CliRun ok = runCli({"demo", "--out", out}, "SENSORPLAN_DATA=" + data.string());
    EXPECT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_NE(ok.out.find(data.string()), std::string::npos) << ok.out;

    // An existing folder without the map: exit 2 naming the missing file.
    const fs::path empty = cliScratch() / "empty-data";
    fs::create_directories(empty);
    const CliRun missing =
        runCli({"demo", "--out", (cliScratch() / "demo-empty").string()}, "SENSORPLAN_DATA=" + empty.string());
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("2link-boxes"), std::string::npos) << missing.err;
}

}  // namespace
