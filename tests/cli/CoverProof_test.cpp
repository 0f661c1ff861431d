// `cover --prove-unreachable` and `grid --prove-unreachable` (a bound on proving cells unreachable),
// the cleaning/proving split of every coverage document, and the progress line on stderr, through
// the real CLI binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/CliJson.h"
#include "common/CliRunner.h"

namespace {

using sensorplan::test::CliRun;
using sensorplan::test::runCli;
namespace fs = std::filesystem;

std::string dataPath(const std::string& name) {
    return (fs::path(SENSORPLAN_DATA_DIR) / name).string();
}

const std::string kBoxes = dataPath("2link-boxes.yaml");
const std::string kRoom = dataPath("maps/room-32-32-4.map");

nlohmann::json jsonOf(const CliRun& r) {
    return sensorplan::test::jsonOfSuccess(r);
}

/// The document without its timings, to compare two runs.
nlohmann::json withoutTimings(nlohmann::json j) {
    j.erase("plan_seconds");
    j.erase("wall_seconds");
    return j;
}

GTEST_TEST(CliCoverProof, EveryMappedCellIsCoveredGivenUpOrProvedUnreachable) {
    const nlohmann::json complete = jsonOf(runCli({"cover", "--scene", kBoxes, "--json"}));
    ASSERT_TRUE(complete.contains("cleaning_moves")) << complete.dump();
    EXPECT_EQ(complete["prove_unreachable"], "all");
    EXPECT_EQ(complete["unproved_cells"], 0);
    EXPECT_EQ(complete["cleaning_moves"].get<int>() + complete["proving_moves"].get<int>(), complete["moves"]);
    EXPECT_GT(complete["proving_moves"].get<int>(), 0);  // the hidden cells cost moves to prove
    // "all" is the default.
    EXPECT_EQ(withoutTimings(jsonOf(runCli({"cover", "--scene", kBoxes, "--json", "--prove-unreachable", "all"}))),
              withoutTimings(complete));
    for (const char* planner : {"OSP", "PDFS", "PDFS-FORGET", "DStarLite"}) {
        const nlohmann::json full = jsonOf(runCli({"cover", "--scene", kBoxes, "--planner", planner, "--json"}));
        for (const char* bound : {"none", "3", "40"}) {
            SCOPED_TRACE(std::string(planner) + " " + bound);
            const nlohmann::json j = jsonOf(
                runCli({"cover", "--scene", kBoxes, "--planner", planner, "--prove-unreachable", bound, "--json"}));
            EXPECT_EQ(j["prove_unreachable"], std::string(bound) == "none" ? "0" : bound);
            EXPECT_LE(j["covered_cells"].get<int>(), j["reachable_cells"].get<int>());
            EXPECT_EQ(
                j["covered_cells"].get<int>() + j["unproved_cells"].get<int>() + j["unreachable_cells"].get<int>(),
                j["mapped_cells"].get<int>());
            // What is claimed unreachable is unreachable: at most the oracle's unreachable cells.
            EXPECT_LE(j["unreachable_cells"].get<int>(),
                      j["mapped_cells"].get<int>() - j["reachable_cells"].get<int>());
            EXPECT_EQ(j["unreachable"], j["unreachable_cells"].get<int>() > 0);
            EXPECT_EQ(j["unproved_cells"].get<int>() > 0, j["unreachable_cells"] == 0);
            EXPECT_EQ(j["cleaning_moves"].get<int>() + j["proving_moves"].get<int>(), j["moves"]);
            // The complete run cut short: its trajectory is a prefix of the complete one's, cut at most
            // N + 1 moves after the last new cell (a P-DFS back-search may run a little past).
            const auto& t = j["trajectory"];
            ASSERT_LE(t.size(), full["trajectory"].size());
            for (std::size_t k = 0; k < t.size(); ++k) ASSERT_EQ(t[k], full["trajectory"][k]) << k;
            if (j["unproved_cells"].get<int>() > 0 && std::string(planner) != "PDFS" &&
                std::string(planner) != "PDFS-FORGET")
                EXPECT_EQ(j["proving_moves"].get<int>(), (std::string(bound) == "none" ? 0 : std::stoi(bound)) + 1);
        }
    }
}

GTEST_TEST(CliCoverProof, BadBoundsAndRunsThatTakeNoBoundAreRefused) {
    for (const char* bad : {"-3", "abc", "0x10", "1e3", "", "10000000000000"}) {
        const CliRun r = runCli({"cover", "--scene", kBoxes, "--prove-unreachable", bad});
        EXPECT_EQ(r.exitCode, 2) << bad;
        EXPECT_NE(r.err.find("--prove-unreachable"), std::string::npos) << r.err;
    }
    CliRun r;
    for (const char* alg : {"osp", "cell-closing"}) {
        std::vector<std::string> args = {
            "grid", "--map", kRoom, "--algorithm", alg, "--start", "1,1", "--prove-unreachable", "5"};
        if (std::string(alg) == "osp") args.insert(args.end(), {"--goal", "30,30"});
        r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << alg;
        EXPECT_NE(r.err.find("--prove-unreachable"), std::string::npos) << r.err;
    }
}

GTEST_TEST(CliCoverProof, GridCoverageReportsTheSplitAndTheBound) {
    for (const char* alg : {"cover-osp", "cover-pdfs", "cell-closing"}) {
        SCOPED_TRACE(alg);
        const nlohmann::json j =
            jsonOf(runCli({"grid", "--map", kRoom, "--algorithm", alg, "--start", "1,1", "--json"}));
        EXPECT_EQ(j["cleaning_moves"].get<int>() + j["proving_moves"].get<int>(), j["moves"]);
        EXPECT_GT(j["cleaning_moves"].get<int>(), 0);
        EXPECT_EQ(j.contains("unproved_cells"), std::string(alg) != "cell-closing");
    }
    const nlohmann::json j = jsonOf(runCli(
        {"grid", "--map", kRoom, "--algorithm", "cover-osp", "--start", "1,1", "--prove-unreachable", "2", "--json"}));
    EXPECT_EQ(j["prove_unreachable"], "2");
    EXPECT_LE(j["covered"].get<int>(), j["reachable"].get<int>());
    // Every reachable cell is covered or given up (never claimed unreachable).
    EXPECT_GE(j["covered"].get<int>() + j["unproved_cells"].get<int>(), j["reachable"].get<int>());
    EXPECT_LE(j["covered"].get<int>() + j["unproved_cells"].get<int>(), j["width"].get<int>() * j["height"].get<int>());
}

GTEST_TEST(CliProgress, ALineOnStderrOnlyWhenAskedForAndTheSameStdout) {
    const std::vector<std::vector<std::string>> runs = {
        {"grid", "--map", kRoom, "--algorithm", "cover-pdfs", "--start", "1,1", "--json"},
        {"grid", "--map", kRoom, "--algorithm", "osp", "--start", "1,1", "--goal", "30,30", "--json"},
        {"cover", "--scene", kBoxes, "--json"},
        {"plan", "--scene", kBoxes, "--json"},
    };
    for (const auto& args : runs) {
        std::string line;
        for (const std::string& a : args) line += a + " ";
        SCOPED_TRACE(line);
        const CliRun quiet = runCli(args);  // stderr is a file here, not a terminal
        const CliRun off = runCli(args, "SENSORPLAN_PROGRESS=0");
        const CliRun forced = runCli(args, "SENSORPLAN_PROGRESS=1");
        ASSERT_EQ(quiet.exitCode, 0) << quiet.err;
        ASSERT_EQ(forced.exitCode, 0) << forced.err;
        EXPECT_EQ(quiet.err, "");
        EXPECT_EQ(off.err, "");
        EXPECT_NE(forced.err.find(" moves, "), std::string::npos) << forced.err;
        EXPECT_NE(forced.err.find(" marks"), std::string::npos) << forced.err;
        ASSERT_FALSE(forced.err.empty());
        EXPECT_EQ(forced.err.back(), '\n');
        const bool cover = args[0] == "cover" || (args[0] == "grid" && args[4] == "cover-pdfs");
        EXPECT_EQ(forced.err.find(", cells ") != std::string::npos, cover) << forced.err;
        EXPECT_EQ(withoutTimings(sensorplan::test::jsonOutput(forced)),
                  withoutTimings(sensorplan::test::jsonOutput(quiet)));
    }
}

}  // namespace
