// OMPL's per-state warnings through the CLI: RRTConnect warns once per invalid goal state it
// draws; the CLI folds a run of them into one line with the count (issue 27 item 6).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "common/CliRunner.h"

namespace {

namespace fs = std::filesystem;
using sensorplan::test::CliRun;
using sensorplan::test::runCli;

GTEST_TEST(CliOmplWarnings, InvalidGoalStatesAreOneLineWithACount) {
    // panda-shelf's goal point has configurations inside the shelf's boards: with seed 1 RRTConnect
    // draws two of them (two OMPL warnings, two lines each, before the fold).
    const std::string scene = (fs::path(SENSORPLAN_DATA_DIR) / "arms" / "panda-shelf.yaml").string();
    const CliRun r = runCli({"plan", "--scene", scene, "--planner", "RRTConnect", "--time", "2", "--seed", "1"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::istringstream lines(r.err);
    std::size_t about = 0;
    std::string folded;
    for (std::string line; std::getline(lines, line);)
        if (line.find("invalid goal state") != std::string::npos) {
            ++about;
            folded = line;
        }
    EXPECT_EQ(about, 1u) << r.err;
    EXPECT_EQ(folded, "Warning: RRTConnect: Skipping invalid goal state (invalid state) (2 times)") << r.err;
    EXPECT_EQ(r.err.find("at line"), std::string::npos) << r.err;  // no OMPL source locations
    EXPECT_EQ(r.err.find("Debug:"), std::string::npos) << r.err;
}

}  // namespace
