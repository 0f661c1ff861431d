// `sensorplan scene check --goals`: the first contact (link, obstacle, depth) of the start and of
// every goal configuration, or the nearest pair when free, judged against the library's own
// CollisionWorld::contact on the same configurations.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/CliJson.h"
#include "common/CliRunner.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/scene/Scene.h"

namespace {

using namespace sensorplan;
using sensorplan::test::CliRun;
using sensorplan::test::runCli;
namespace fs = std::filesystem;

const fs::path kArms = fs::path(SENSORPLAN_DATA_DIR) / "arms";

Eigen::VectorXd vectorOf(const nlohmann::json& values) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) q[static_cast<Eigen::Index>(i)] = values[i].get<double>();
    return q;
}

/// Every entry of @p each agrees with @p scene's world: a contact is the one contact(q) reports,
/// with a depth; a free configuration has none and a distance of at least 0.
void expectAgreesWithTheWorld(const Scene& scene, const nlohmann::json& entry) {
    const Eigen::VectorXd q = vectorOf(entry["configuration"]);
    const std::optional<Contact> c = scene.world().contact(q);
    EXPECT_EQ(entry["touching"].get<bool>(), c.has_value());
    EXPECT_EQ(entry["free"].get<bool>(), !c.has_value());
    ASSERT_FALSE(entry["link"].is_null());
    if (c) {
        EXPECT_EQ(entry["shape"], c->first);
        EXPECT_EQ(entry["obstacle"], c->second);
        EXPECT_LE(entry["distance"].get<double>(), 0.0);
    } else {
        EXPECT_GE(entry["distance"].get<double>(), 0.0);
    }
}

GTEST_TEST(CliSceneCheckGoals, NamesTheFirstLinkAndObstacleOfEveryGoalConfiguration) {
    // The UR5 on its table reaching beside a bin: most goal configurations put the upper arm or the
    // wrist into the table.
    const std::string path = (kArms / "ur5-table-bins.yaml").string();
    const CliRun r = runCli({"scene", "check", path, "--goals", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = sensorplan::test::jsonOutput(r);
    const nlohmann::json& each = j["goal"]["each"];
    ASSERT_EQ(each.size(), j["goal"]["configurations"].get<std::size_t>());
    const Scene scene = Scene::load(path);
    std::size_t free = 0, touching = 0;
    for (const nlohmann::json& entry : each) {
        expectAgreesWithTheWorld(scene, entry);
        free += entry["free"].get<bool>();
        touching += entry["touching"].get<bool>();
    }
    EXPECT_EQ(free, j["goal"]["free_configurations"].get<std::size_t>());
    EXPECT_GT(touching, 0u);
    EXPECT_GT(free, 0u);
    expectAgreesWithTheWorld(scene, j["start"]["contact"]);

    const CliRun text = runCli({"scene", "check", path, "--goals"});
    ASSERT_EQ(text.exitCode, 0) << text.err;
    EXPECT_NE(text.out.find("goal configurations (the first contact"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("NOT FREE: upper_arm_link touches \"table\" (depth "), std::string::npos) << text.out;
    // Without --goals the report is what it was.
    const nlohmann::json plain = sensorplan::test::jsonOutput(runCli({"scene", "check", path, "--json"}));
    EXPECT_FALSE(plain["goal"].contains("each"));
    EXPECT_FALSE(plain["start"].contains("contact"));
}

GTEST_TEST(CliSceneCheckGoals, AStartInCollisionNamesWhatItTouches) {
    // A planar 2-link arm stretched along x: its second link (x 5..10) runs through the block at x = 7.
    const fs::path p = sensorplan::test::cliScratch() / "goals-start-in-block.yaml";
    std::ofstream(p) << "arm:\n  type: planar\n  links:\n"
                        "    - {length: 5, limits: [-2.0944, 2.0944], geometry: [{type: capsule, radius: 0.2}]}\n"
                        "    - {length: 5, limits: [-2.0944, 2.0944], geometry: [{type: capsule, radius: 0.2}]}\n"
                        "obstacles:\n  - {type: box, name: block, size: [1, 1, 2], xyz: [7, 0, 0]}\n"
                        "task_grid: {center: [0, 0], cells: [20, 20], cell_size: 1}\ngraph: {type: sheets}\n"
                        "motion: {resolution: 0.02}\nstart: [0, 0]\ngoal: {point: [-3.5, 6.5]}\n";
    const CliRun r = runCli({"scene", "check", p.string(), "--goals", "--json"});
    ASSERT_EQ(r.exitCode, 3) << r.err;
    const nlohmann::json j = sensorplan::test::jsonOutput(r);
    const nlohmann::json& start = j["start"]["contact"];
    EXPECT_TRUE(start["touching"].get<bool>());
    EXPECT_EQ(start["link"], "link2");
    EXPECT_EQ(start["obstacle"], "block");
    EXPECT_LT(start["distance"].get<double>(), 0.0);
    EXPECT_EQ(j["goal"]["each"].size(), j["goal"]["configurations"].get<std::size_t>());
}

}  // namespace
