/// One definition of a free motion: `plan`, `cover` and `demo` run the agents directly with the
/// scene's ArmSensor, `benchmark` runs them inside OMPL's SensorBasedPlanner through the
/// ArmMotionValidator, and both ask CollisionWorld::motionFree, so the same agent on the same scene
/// makes the same moves and motion checks in each.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/BundledScenes.h"
#include "common/CliJson.h"
#include "common/CliRunner.h"
#include "common/ParallelCases.h"
#include "sensorplan/scene/Scene.h"

namespace {

using namespace sensorplan::test;
namespace fs = std::filesystem;

/// The per-run properties of @p planner's runs in an OMPL benchmark log (Benchmark::saveResultsToStream):
/// the planner's name on a line, "N common properties" and N lines, "K properties for each run" and
/// K names, "R runs" and R lines of K values each followed by "; ". Empty when the planner is absent
/// or the block is malformed (the caller's assertions then say so).
std::vector<std::map<std::string, std::string>> runsOf(const std::string& log, const std::string& planner) {
    std::vector<std::string> lines;
    std::istringstream in(log);
    for (std::string l; std::getline(in, l);) {
        if (!l.empty() && l.back() == '\r') l.pop_back();
        lines.push_back(l);
    }
    auto count = [](const std::string& line, const std::string& suffix) -> std::optional<std::size_t> {
        if (line.size() <= suffix.size() || line.compare(line.size() - suffix.size(), suffix.size(), suffix) != 0)
            return std::nullopt;
        const std::string n = line.substr(0, line.size() - suffix.size());
        if (n.empty() || !std::all_of(n.begin(), n.end(), [](unsigned char c) { return std::isdigit(c); }))
            return std::nullopt;
        return std::stoul(n);
    };
    std::vector<std::map<std::string, std::string>> runs;
    for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
        // OMPL names its geometric planners "geometric_<name>"; ours keep their names.
        if (lines[i] != planner && lines[i] != "geometric_" + planner) continue;
        std::size_t k = i + 1;
        const auto common = count(lines[k], " common properties");
        if (!common) continue;
        k += 1 + *common;
        const auto nprops = k < lines.size() ? count(lines[k], " properties for each run") : std::nullopt;
        if (!nprops || k + 1 + *nprops >= lines.size()) return {};
        const std::vector<std::string> names(lines.begin() + static_cast<long>(k + 1),
                                             lines.begin() + static_cast<long>(k + 1 + *nprops));
        k += 1 + *nprops;
        const auto nruns = count(lines[k], " runs");
        if (!nruns || k + *nruns >= lines.size()) return {};
        for (std::size_t r = 0; r < *nruns; ++r) {
            const std::string& values = lines[k + 1 + r];
            std::map<std::string, std::string> run;
            std::size_t at = 0;
            for (const std::string& name : names) {
                const std::size_t end = values.find("; ", at);
                if (end == std::string::npos) return {};
                run[name] = values.substr(at, end - at);
                at = end + 2;
            }
            runs.push_back(std::move(run));
        }
        return runs;
    }
    return runs;
}

nlohmann::json jsonOf(const CliRun& r) {
    return sensorplan::test::jsonOfSuccess(r);
}

using sensorplan::test::bundledScenes;

GTEST_TEST(SensorPath, BenchmarkLogsWhatPlanJsonReportsForOspOnEveryBundledSceneWithAGoal) {
    const std::vector<fs::path> scenes = bundledScenes();
    ASSERT_GE(scenes.size(), 11u);
    std::atomic<int> checked{0};
    sensorplan::testing::forEachCase(scenes.size(), [&](std::size_t k) {
        const fs::path& scene = scenes[k];
        if (!sensorplan::Scene::load(scene.string()).hasGoal()) return;
        SCOPED_TRACE(scene.filename().string());
        const nlohmann::json plan = jsonOf(runCli({"plan", "--scene", scene.string(), "--planner", "OSP", "--json"}));
        ASSERT_TRUE(plan.contains("state_checks")) << plan.dump();
        const std::string log = (cliScratch() / (scene.stem().string() + ".log")).string();
        const CliRun bench = runCli(
            {"benchmark", "--scene", scene.string(), "--planners", "OSP", "--runs", "1", "--time", "10", "--log", log});
        ASSERT_EQ(bench.exitCode, 0) << bench.err;
        const auto runs = runsOf(readWhole(log), "OSP");
        ASSERT_EQ(runs.size(), 1u) << readWhole(log);
        const auto& run = runs.front();
        ASSERT_TRUE(run.count("state_checks INTEGER")) << readWhole(log);
        ASSERT_TRUE(run.count("motion_checks INTEGER")) << readWhole(log);
        // The state checks cannot agree: inside OMPL the planner also checks its start state, connects it
        // to a vertex (a motion check) and checks every goal state twice (as a state and as the vertex it
        // connects to), where the direct run checks each goal vertex once and starts from the vertex the
        // loader connected. Those checks only add to the benchmark's count.
        EXPECT_GE(std::stoull(run.at("state_checks INTEGER")), plan["state_checks"].get<std::uint64_t>());
        EXPECT_EQ(std::to_string(plan["motion_checks"].get<std::uint64_t>()), run.at("motion_checks INTEGER"));
        if (run.count("moves INTEGER")) {
            EXPECT_EQ(std::to_string(plan["moves"].get<std::uint64_t>()), run.at("moves INTEGER"));
        }
        if (run.count("failed_moves INTEGER")) {
            EXPECT_EQ(std::to_string(plan["failed_moves"].get<std::uint64_t>()), run.at("failed_moves INTEGER"));
        }
        EXPECT_GT(plan["state_checks"].get<std::uint64_t>(), 0u);
        ++checked;
    });
    EXPECT_GE(checked.load(), 10);
}

GTEST_TEST(SensorPath, TheDemosRowsSenseThroughOneCheckerAndCountAsPlanAndCoverDo) {
    // The observable: each row names the checker read off the problem it ran on, and the demo's
    // OSP rows make exactly the checks `plan` and `cover` make (which are `benchmark`'s, above).
    const std::string out = (cliScratch() / "demo-sensor-path").string();
    const CliRun demo = runCli({"demo", "--out", out, "--time", "1"});
    ASSERT_EQ(demo.exitCode, 0) << demo.err;
    const nlohmann::json record = nlohmann::json::parse(readWhole(fs::path(out) / "demo.json"));
    const nlohmann::json& rows = record.at("arm");
    ASSERT_GE(rows.size(), 6u) << record.dump(2);
    const std::string checker = rows[0].at("checker");
    EXPECT_NE(checker.find("CollisionWorld::motionFree"), std::string::npos) << checker;
    std::vector<std::string> planners;
    for (const auto& row : rows) {
        EXPECT_EQ(row.at("checker"), checker) << row.dump();
        planners.push_back(row.at("planner"));
    }
    for (const char* p : {"OSP", "PDFS", "RRTConnect", "PRM"})
        EXPECT_NE(std::find(planners.begin(), planners.end(), p), planners.end()) << p;
    EXPECT_NE(demo.out.find("one checker: " + checker), std::string::npos) << demo.out;

    const std::string scene = (fs::path(SENSORPLAN_DATA_DIR) / "2link-boxes.yaml").string();
    const nlohmann::json plan = jsonOf(runCli({"plan", "--scene", scene, "--planner", "OSP", "--json"}));
    const nlohmann::json cover = jsonOf(runCli({"cover", "--scene", scene, "--planner", "OSP", "--json"}));
    int matched = 0;
    for (const auto& row : rows) {
        if (row.at("planner") != "OSP") continue;
        const nlohmann::json& single = row.at("problem") == "find-goal" ? plan : cover;
        SCOPED_TRACE(row.at("problem").get<std::string>());
        EXPECT_EQ(row.at("state_checks"), single.at("state_checks"));
        EXPECT_EQ(row.at("motion_checks"), single.at("motion_checks"));
        EXPECT_EQ(row.at("moves"), single.at("moves"));
        ++matched;
    }
    EXPECT_EQ(matched, 2);
}

}  // namespace
