// A lattice above the 2^22 vertices a scene maps to task cells at load (panda-fine-shelf, 16^7
// vertices) from the command line: plan (with a picture: every cell drawn as mapped), scene check
// (mapped_cells null; free starts suggested from around the start vertex), cover refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/CliRunner.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/scene/Scene.h"

namespace {

using sensorplan::test::cliScratch;
using sensorplan::test::runCli;

const std::string kScene = std::string(SENSORPLAN_DATA_DIR) + "/arms/panda-fine-shelf.yaml";

// Setup: plan on panda-fine-shelf by bundled name, OSP with focused marking, with a picture. Expect
// the goal reached, the 16^7 vertices reported, the trajectory ending at the goal vertex's
// configuration, the picture written.
GTEST_TEST(LargeLattice, PlanReachesTheJointGoalAndDraws) {
    const std::string png = (cliScratch() / "panda-fine-shelf.png").string();
    const auto run = runCli({"plan", "--scene", "panda-fine-shelf", "--planner", "OSP", "--marking", "focused",
                             "--json", "--picture", png});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    EXPECT_TRUE(j.at("reached").get<bool>());
    EXPECT_EQ(j.at("vertices").get<std::uint64_t>(), 268435456u);
    const sensorplan::Scene scene = sensorplan::Scene::load(kScene);
    const Eigen::VectorXd goal = scene.goalConfigurations().front();
    const auto last = j.at("trajectory").back().get<std::vector<double>>();
    ASSERT_EQ(last.size(), 7u);
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(last[static_cast<std::size_t>(i)], goal[i], 1e-9) << i;
    EXPECT_GT(std::filesystem::file_size(png), 10000u);
}

// Setup: panda-fine-shelf with its start moved into the floor, then as bundled, through scene check;
// then cover. Expect mapped_cells null, three suggested starts each free in the scene's world (the
// oracle) and no farther than a few lattice spacings; the bundled scene ok; cover refused (exit 2)
// naming the limit.
GTEST_TEST(LargeLattice, SceneCheckSuggestsFreeStartsAndCoverIsRefused) {
    std::ifstream in(kScene);
    std::ostringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    const std::string start = "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]";
    ASSERT_NE(yaml.find(start), std::string::npos);
    yaml.replace(yaml.find(start), start.size(), "start: [0, 1.7628, 0, -0.0698, 0, 1.571, 0.785]");
    const std::string urdf = "urdf: urdf/panda.urdf";
    yaml.replace(yaml.find(urdf), urdf.size(), "urdf: " + std::string(SENSORPLAN_DATA_DIR) + "/arms/urdf/panda.urdf");
    const std::string bad = (cliScratch() / "panda-fine-floor.yaml").string();
    std::ofstream(bad) << yaml;
    const auto run = runCli({"scene", "check", bad, "--json"});
    ASSERT_EQ(run.exitCode, 3) << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    EXPECT_TRUE(j.at("mapped_cells").is_null());
    EXPECT_FALSE(j.at("start").at("free").get<bool>());
    const sensorplan::Scene scene = sensorplan::Scene::load(kScene);  // the same arm and world
    ASSERT_EQ(j.at("suggested_starts").size(), 3u);
    for (const auto& s : j.at("suggested_starts")) {
        const auto q = s.at("configuration").get<std::vector<double>>();
        EXPECT_TRUE(scene.world().stateValid(Eigen::Map<const Eigen::VectorXd>(q.data(), 7)));
        EXPECT_LT(s.at("distance").get<double>(), 1.0);
    }

    const auto ok = runCli({"scene", "check", "panda-fine-shelf", "--json"});
    EXPECT_EQ(ok.exitCode, 0) << ok.err;
    const auto cover = runCli({"cover", "--scene", "panda-fine-shelf"});
    EXPECT_EQ(cover.exitCode, 2);
    EXPECT_NE(cover.err.find("cover needs the task cell of every vertex"), std::string::npos) << cover.err;
    EXPECT_NE(cover.err.find("4194304"), std::string::npos) << cover.err;
    EXPECT_TRUE(cover.out.empty());
}

}  // namespace

namespace {

// Setup: plan on panda-fine-shelf with the incremental marking, which marks the ball around the goal
// (millions of vertices, gigabytes) before its first move, under --memory 128. The estimate before
// the run cannot count a lazily mapped lattice's vertices, so the run itself is bounded. Expect exit 0
// with stopped: true, not reached, the warning on stderr naming --memory, and marks made (it did run).
GTEST_TEST(LargeLattice, MemoryBoundsTheRunItself) {
    const auto run = sensorplan::test::runCli({"plan", "--scene", "panda-fine-shelf", "--planner", "OSP", "--marking",
                                               "incremental", "--memory", "128", "--json"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    EXPECT_TRUE(j.at("stopped").get<bool>());
    EXPECT_FALSE(j.at("reached").get<bool>());
    EXPECT_GT(j.at("marks").get<std::uint64_t>(), 0u);
    EXPECT_NE(run.err.find("more than --memory 128 MiB"), std::string::npos) << run.err;
}

}  // namespace
