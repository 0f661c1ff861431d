// The real-arm scenes (environments/arms) from the command line: found by name, planned by OSP and
// PDFS to the goal, drawn; the longer runs (proofs, coverage) are docs/BENCHMARKS.md's.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "common/CliRunner.h"
#include "common/ParallelCases.h"

namespace {

using sensorplan::test::cliScratch;
using sensorplan::test::runCli;

// Setup: ur5-table-bins (6 joints, 1.1 M vertices) and panda-shelf (7 joints, 2.1 M vertices) by
// bundled name, OSP and PDFS with focused marking. Expect the goal reached, a trajectory of moves + 1
// configurations of every joint, and a picture written.
GTEST_TEST(ArmScenes, OspAndPdfsReachTheGoalOnTheUr5AndPandaScenes) {
    const char* scenes[] = {"ur5-table-bins", "panda-shelf"};
    const char* planners[] = {"OSP", "PDFS"};
    sensorplan::testing::forEachCase(4, [&](std::size_t k) {
        const std::string scene = scenes[k / 2], planner = planners[k % 2];
        const std::string png = (cliScratch() / (scene + "-" + planner + ".png")).string();
        const auto run = runCli(
            {"plan", "--scene", scene, "--planner", planner, "--marking", "focused", "--json", "--picture", png});
        ASSERT_EQ(run.exitCode, 0) << scene << " " << planner << ": " << run.err;
        const nlohmann::json j = nlohmann::json::parse(run.out);
        EXPECT_TRUE(j.at("reached").get<bool>()) << scene << " " << planner;
        const auto& trajectory = j.at("trajectory");
        EXPECT_EQ(trajectory.size(), j.at("moves").get<std::size_t>() + 1);
        EXPECT_EQ(trajectory.front().size(), j.at("joint_names").size());
        EXPECT_EQ(j.at("joint_names").size(), scene == "panda-shelf" ? 7u : 6u);
        EXPECT_GT(std::filesystem::file_size(png), 10000u);
    });
}

// Setup: scene check on the unreachable one. Expect start and goal both free (the goal is
// unreachable because the pillar cuts the pan range, not because it collides): exit 0.
GTEST_TEST(ArmScenes, ThePillarScenesGoalIsFreeButOnTheOtherSide) {
    const auto run = runCli({"scene", "check", "ur5-pillar-unreachable", "--json"});
    ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    EXPECT_TRUE(j.at("start").at("free").get<bool>());
    EXPECT_TRUE(j.at("goal").at("free").get<bool>());
    EXPECT_EQ(j.at("vertices").get<std::uint64_t>(), 1105920u);
}

// Setup: OSP on the pillar scene, whose proof of unreachability takes seconds (docs/BENCHMARKS.md),
// with --time 0.1 on plan and on cover. Expect each run stopped by the limit (stopped: true, neither
// reached nor unreachable claimed, cover's unreachable_cells null), its time at least the limit
// (wall_seconds: cover spends it building the goal groups), and exit 0.
GTEST_TEST(ArmScenes, TimeLimitsStopTheThesissAgentsToo) {
    for (const char* command : {"plan", "cover"}) {
        std::vector<std::string> args = {command, "--scene", "ur5-pillar-unreachable", "--time", "0.1", "--json"};
        if (std::string(command) == "cover") args.push_back("--no-oracle");  // the oracle has no time limit
        const auto run = runCli(args);
        ASSERT_EQ(run.exitCode, 0) << command << ": " << run.err;
        const nlohmann::json j = nlohmann::json::parse(run.out);
        EXPECT_TRUE(j.at("stopped").get<bool>()) << command;
        EXPECT_FALSE(j.at("unreachable").get<bool>()) << command;
        if (std::string(command) == "plan") {
            EXPECT_FALSE(j.at("reached").get<bool>());
        } else {
            EXPECT_TRUE(j.at("unreachable_cells").is_null());
        }
        EXPECT_GE(j.at("wall_seconds").get<double>(), 0.1) << command;
    }
}

}  // namespace
