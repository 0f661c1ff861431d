// `sensorplan scene check`: bounds, reach, start and goal checked through the real CLI binary, and
// the free starts it suggests pasted back into the scene file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/CliJson.h"
#include "common/CliRunner.h"
#include "sensorplan/scene/Scene.h"

namespace {

using namespace sensorplan;
using sensorplan::test::CliRun;
using sensorplan::test::cliScratch;
using sensorplan::test::readWhole;
using sensorplan::test::runCli;
namespace fs = std::filesystem;

const std::string kData = SENSORPLAN_DATA_DIR;

nlohmann::json parsed(const CliRun& r) {
    return sensorplan::test::jsonOutput(r);
}

/// 2link-boxes without its mesh pillar (so that the copy loads from the scratch folder) and with
/// @p startLine for its start.
std::string twoLinkBoxesWith(const std::string& startLine) {
    std::string text = readWhole(fs::path(kData) / "2link-boxes.yaml");
    std::string out, line;
    std::istringstream in(text);
    while (std::getline(in, line)) {
        if (line.find("type: mesh") != std::string::npos) continue;
        if (line.rfind("start:", 0) == 0) line = startLine;
        out += line + "\n";
    }
    return out;
}

fs::path writeScene(const std::string& name, const std::string& text) {
    const fs::path p = cliScratch() / name;
    std::ofstream(p) << text;
    return p;
}

std::string yamlList(const nlohmann::json& values) {
    std::string s = "[";
    for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + values[i].dump();
    return s + "]";
}

GTEST_TEST(CliSceneCheck, ReportsBoundsReachAndAFreeStartAndGoal) {
    const CliRun r = runCli({"scene", "check", "2link-boxes", "--json"});  // a bundled name
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = parsed(r);
    EXPECT_EQ(j["name"], "2link-boxes");
    EXPECT_EQ(j["arm"], "planar");
    EXPECT_EQ(j["dof"], 2);
    EXPECT_EQ(j["joint_names"].size(), 2u);
    EXPECT_EQ(j["obstacles"], 5);
    // The pillar (radius 0.9 round x = -6.5) is the westmost, the east block (7.2 +- 0.8) the eastmost.
    EXPECT_NEAR(j["obstacle_bounds"]["min"][0].get<double>(), -7.4, 0.05);
    EXPECT_NEAR(j["obstacle_bounds"]["max"][0].get<double>(), 8.0, 1e-6);
    EXPECT_EQ(j["task_grid"]["width"], 20);
    EXPECT_EQ(j["task_grid"]["min"], nlohmann::json::array({-10.0, -10.0}));
    EXPECT_EQ(j["task_grid"]["max"], nlohmann::json::array({10.0, 10.0}));
    // Links of 5 and 5 from the origin: at most 10, and the samples come close.
    EXPECT_LE(j["reach"].get<double>(), 10.0 + 1e-9);
    EXPECT_GT(j["reach"].get<double>(), 9.95);
    EXPECT_EQ(j["base"], nlohmann::json::array({0.0, 0.0, 0.0}));
    EXPECT_EQ(j["start"]["configuration"], nlohmann::json::array({-1.2, 1.0}));
    EXPECT_EQ(j["start"]["free"], true);
    EXPECT_TRUE(j["start"]["problem"].is_null());
    EXPECT_EQ(j["goal"]["kind"], "point");
    EXPECT_EQ(j["goal"]["free"], true);
    EXPECT_GT(j["goal"]["free_configurations"].get<int>(), 0);
    EXPECT_TRUE(j["suggested_starts"].empty());
    EXPECT_EQ(j["ok"], true);

    const CliRun text = runCli({"scene", "check", (fs::path(kData) / "2link-boxes.yaml").string()});
    EXPECT_EQ(text.exitCode, 0) << text.err;
    EXPECT_NE(text.out.find("ok: start and goal are free"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("reach"), std::string::npos) << text.out;
}

GTEST_TEST(CliSceneCheck, EveryBundledSceneIsFineButTheOneWithItsGoalInAWall) {
    for (const auto& entry : fs::directory_iterator(kData)) {
        if (entry.path().extension() != ".yaml") continue;
        const std::string name = entry.path().stem().string();
        SCOPED_TRACE(name);
        const CliRun r = runCli({"scene", "check", name, "--json"});
        const nlohmann::json j = parsed(r);
        EXPECT_EQ(j["start"]["free"], true);
        if (name == "2link-unreachable") {  // every goal configuration has a link through a wall
            EXPECT_EQ(r.exitCode, 3) << r.err;
            EXPECT_EQ(j["goal"]["free"], false);
            EXPECT_EQ(j["goal"]["free_configurations"], 0);
            EXPECT_GT(j["goal"]["configurations"].get<int>(), 0);
            EXPECT_EQ(j["ok"], false);
        } else {  // 2link-unreachable-wall: its goal is free, only cut off (plan proves that)
            EXPECT_EQ(r.exitCode, 0) << r.err;
            EXPECT_EQ(j["ok"], true);
        }
        EXPECT_GT(j["reach"].get<double>(), 0.0);
    }
}

GTEST_TEST(CliSceneCheck, AStartInCollisionGetsFreeStartsThatLoad) {
    // Arm stretched along +x: both links through the east block.
    const fs::path scene = writeScene("start-in-block.yaml", twoLinkBoxesWith("start: [0, 0]"));
    const CliRun plan = runCli({"plan", "--scene", scene.string()});
    ASSERT_EQ(plan.exitCode, 2);  // plan refuses such a scene, as before
    EXPECT_NE(plan.err.find("in collision"), std::string::npos) << plan.err;

    const CliRun r = runCli({"scene", "check", scene.string(), "--json"});
    EXPECT_EQ(r.exitCode, 3) << r.err;
    const nlohmann::json j = parsed(r);
    EXPECT_EQ(j["start"]["free"], false);
    EXPECT_NE(j["start"]["problem"].get<std::string>().find("east_block"), std::string::npos) << j.dump();
    EXPECT_EQ(j["goal"]["free"], true);
    EXPECT_EQ(j["ok"], false);
    const nlohmann::json& starts = j["suggested_starts"];
    ASSERT_FALSE(starts.empty()) << j.dump();
    EXPECT_LE(starts.size(), 3u);
    double previous = 0.0;
    for (const nlohmann::json& s : starts) {
        EXPECT_GE(s["distance"].get<double>(), previous);  // nearest first
        previous = s["distance"].get<double>();
        // Pasted into the file, the suggestion loads (free, on a vertex) and plan runs from it.
        const std::string line = "start: " + yamlList(s["configuration"]);
        SCOPED_TRACE(line);
        const fs::path fixed = writeScene("fixed-start.yaml", twoLinkBoxesWith(line));
        EXPECT_NO_THROW(Scene::load(fixed.string()));
        const CliRun again = runCli({"scene", "check", fixed.string(), "--json"});
        EXPECT_EQ(again.exitCode, 0) << again.err << again.out;
    }
    const CliRun text = runCli({"scene", "check", scene.string()});
    EXPECT_EQ(text.exitCode, 3);
    EXPECT_NE(text.out.find("NOT USABLE"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("  start: ["), std::string::npos) << text.out;
}

GTEST_TEST(CliSceneCheck, UnreadableInputExitsTwoWithAMessage) {
    CliRun r = runCli({"scene", "check", "no-such-scene"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("no-such-scene"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("2link-boxes"), std::string::npos) << r.err;  // the bundled names are listed
    EXPECT_TRUE(r.out.empty());
    r = runCli({"scene", "check"});
    EXPECT_EQ(r.exitCode, 2);
    r = runCli({"scene"});
    EXPECT_EQ(r.exitCode, 2);
    const fs::path bad = writeScene("bad.yaml", "arm: {type: planar, links: [{length: -1, continuous: true}]}\n");
    r = runCli({"scene", "check", bad.string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("arm.links[0].length"), std::string::npos) << r.err;
}

}  // namespace
