// `sensorplan plan` and `sensorplan cover` through the real CLI binary, judged by the oracle and by
// the scene's own kinematics.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/BundledScenes.h"
#include "common/CliJson.h"
#include "common/CliRunner.h"
#include "common/ParallelCases.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/scene/Scene.h"

namespace {

using namespace sensorplan;
using sensorplan::test::CliRun;
using sensorplan::test::cliScratch;
using sensorplan::test::runCli;
namespace fs = std::filesystem;

const std::string kData = SENSORPLAN_DATA_DIR;

nlohmann::json jsonOf(const CliRun& r) {
    return sensorplan::test::jsonOfSuccess(r);
}

std::string scenePath(const std::string& name) {
    return (fs::path(kData) / name).string();
}

GTEST_TEST(CliCover, TwoLinkSceneCoversEveryReachableCellWithOspAndPdfs) {
    for (const char* planner : {"OSP", "PDFS", "PDFS-FORGET", "DStarLite"}) {
        SCOPED_TRACE(planner);
        const nlohmann::json j =
            jsonOf(runCli({"cover", "--scene", scenePath("2link-boxes.yaml"), "--planner", planner, "--json"}));
        ASSERT_TRUE(j.contains("covered_cells")) << j.dump();
        EXPECT_EQ(j["planner"], planner);
        EXPECT_EQ(j["problem"], "cover-goal");
        EXPECT_TRUE(j["reached"].is_null());
        EXPECT_GT(j["reachable_cells"].get<int>(), 100);  // a real coverage, not a trivial one
        EXPECT_EQ(j["covered_cells"], j["reachable_cells"]);
        EXPECT_LT(j["covered_cells"].get<int>(), j["mapped_cells"].get<int>());  // the obstacles hide some cells
        EXPECT_GT(j["failed_moves"].get<int>(), 0);
        EXPECT_GT(j["motion_checks"].get<int>(), 0);
        EXPECT_GE(j["state_checks"].get<int>(), j["motion_checks"].get<int>());
        EXPECT_EQ(j["trajectory"].size(), j["moves"].get<std::size_t>() + 1);
    }
}

GTEST_TEST(CliPlan, OspReachesTheGoalInEveryBundledSceneButTheUnreachableOne) {
    // Every *.yaml in environments/: those with "unreachable" in the name must be proved unreachable.
    std::vector<std::string> scenes;
    for (const fs::path& p : sensorplan::test::bundledScenes()) scenes.push_back(p.filename().string());
    ASSERT_GE(scenes.size(), 11u);
    sensorplan::testing::forEachCase(scenes.size(), [&](std::size_t k) {
        const std::string& name = scenes[k];
        SCOPED_TRACE(name);
        const CliRun r = runCli({"plan", "--scene", scenePath(name), "--planner", "OSP", "--json"});
        ASSERT_EQ(r.exitCode, 0) << r.err;  // proved unreachable is an answer too: exit 0
        const nlohmann::json j = jsonOf(r);
        const Scene scene = Scene::load(scenePath(name));
        const bool unreachable = name.find("unreachable") != std::string::npos;
        EXPECT_EQ(j["reached"], !unreachable);
        EXPECT_EQ(j["unreachable"], unreachable);
        EXPECT_EQ(j["stopped"], false);
        // The trajectory: joint vectors, from the start vertex; a reached run ends in the goal cell.
        const nlohmann::json& t = j["trajectory"];
        ASSERT_EQ(t.size(), j["moves"].get<std::size_t>() + 1);
        // It starts at a vertex nearest the start configuration: scene.startVertex(), or on a tie (a
        // start midway between lattice values, as in workcell-6dof) one as near, which the planner
        // chose by OMPL's distance.
        const VertexId startVertex = j["start_vertex"].get<VertexId>();
        const Eigen::VectorXd first = scene.configuration(startVertex);
        if (startVertex != scene.startVertex()) {
            EXPECT_NEAR((first - scene.start()).norm(),
                        (scene.configuration(scene.startVertex()) - scene.start()).norm(), 1e-9);
        }
        ASSERT_EQ(t[0].size(), static_cast<std::size_t>(scene.dof()));
        for (int i = 0; i < scene.dof(); ++i) EXPECT_NEAR(t[0][i].get<double>(), first[i], 1e-12);
        Eigen::VectorXd last(scene.dof());
        for (int i = 0; i < scene.dof(); ++i) last[i] = t.back()[i].get<double>();
        if (!unreachable) {
            if (scene.goal().kind == SceneGoal::Kind::TaskPoint) {
                EXPECT_EQ(scene.taskCell(last), scene.goal().cell);
            } else {  // a joint goal: the run ends on the goal's vertex
                ASSERT_EQ(scene.goal().kind, SceneGoal::Kind::Joints);
                EXPECT_LT((last - scene.configuration(scene.goalVertices().front())).norm(), 1e-9);
            }
            EXPECT_TRUE(scene.world().stateValid(last));
        } else if (name == "2link-unreachable.yaml") {
            // Every goal configuration has a link through a wall: the planner (like every planner
            // posed through OMPL) checks the goal states first and refuses them without a move.
            EXPECT_EQ(j["moves"], 0);
            EXPECT_EQ(j["failed_moves"], 0);
            EXPECT_GT(j["state_checks"].get<int>(), 0);
        } else {  // a free goal walled off: proved by exploring
            EXPECT_GT(j["failed_moves"].get<int>(), 0);
        }
        // Computation only is part of the solve's wall time, which is part of the process's.
        EXPECT_LE(j["plan_seconds"].get<double>(), j["wall_seconds"].get<double>());
        EXPECT_LE(j["wall_seconds"].get<double>(), r.seconds);
    });
}

GTEST_TEST(CliPlan, PdfsAndDfsAgreeWithOspOnReachability) {
    for (const char* planner : {"pdfs", "Dfs"}) {  // case does not matter
        SCOPED_TRACE(planner);
        const nlohmann::json a =
            jsonOf(runCli({"plan", "--scene", scenePath("2link-boxes.yaml"), "--planner", planner, "--json"}));
        EXPECT_EQ(a["reached"], true);
        const nlohmann::json b =
            jsonOf(runCli({"plan", "--scene", scenePath("2link-unreachable.yaml"), "--planner", planner, "--json"}));
        EXPECT_EQ(b["reached"], false);
        EXPECT_EQ(b["unreachable"], true);
    }
}

GTEST_TEST(CliPlan, TheSummaryWithoutJson) {
    const CliRun r = runCli({"plan", "--scene", scenePath("2link-unreachable.yaml")});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("goal proved unreachable"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("motion checks"), std::string::npos) << r.out;
    const CliRun c = runCli({"cover", "--scene", scenePath("scara-buckets.yaml")});
    EXPECT_EQ(c.exitCode, 0) << c.err;
    EXPECT_NE(c.out.find("reachable (oracle)"), std::string::npos) << c.out;
}

GTEST_TEST(CliScene, BadInputExitsWithCodeTwoAndAMessage) {
    const std::string scene = scenePath("2link-boxes.yaml");
    // plan takes OMPL's planners too (step 3), so an unknown name lists both kinds.
    CliRun r = runCli({"plan", "--scene", scene, "--planner", "RRTfoo"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("\"RRTfoo\""), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("OSP, PDFS, DFS, DStarLite, RRT, RRTConnect"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
    r = runCli({"plan", "--scene", scene, "--planner", "RRTConnect", "--json", "--time", "5"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(jsonOf(r)["reached"], true);
    r = runCli({"plan", "--scene", scene, "--planner", "RRTConnect", "--time", "-1"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--time"), std::string::npos) << r.err;

    r = runCli({"cover", "--scene", scene, "--planner", "DFS"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("OSP, PDFS, PDFS-FORGET"), std::string::npos) << r.err;

    r = runCli({"plan", "--scene", scene, "--marking", "lazy"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--marking \"lazy\""), std::string::npos) << r.err;

    r = runCli({"plan", "--scene", "/nonexistent/scene.yaml"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/nonexistent/scene.yaml"), std::string::npos) << r.err;

    r = runCli({"plan"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--scene"), std::string::npos) << r.err;

    const fs::path bad = cliScratch() / "bad-scene.yaml";
    std::ofstream(bad) << "arm: {type: planar, links: [{length: -1, continuous: true}]}\n";
    r = runCli({"cover", "--scene", bad.string(), "--json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(bad.string() + ":1: arm.links[0].length"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

GTEST_TEST(CliScene, ABundledSceneCanBeNamedWithoutItsPath) {
    const nlohmann::json j = jsonOf(runCli({"plan", "--scene", "2link-boxes", "--json"}));
    EXPECT_EQ(j["name"], "2link-boxes");
    EXPECT_EQ(j["reached"], true);
}

}  // namespace
