// The published arm descriptions bundled in environments/arms/published (example-robot-data's Panda,
// panda_collision.urdf, UR5, ur5_joint_limited_robot.urdf with its STL collision meshes, and Kinova
// Jaco2, kinova.urdf with its decimated Collada meshes; bullet3's KUKA iiwa, model.urdf with its STL
// meshes) load as ROS loads them, with their licence files beside them; each stands on its table
// through an allowed contact, and OSP, PDFS and RRTConnect reach its goal (issue 27 item 8).
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>

#include "common/CliJson.h"
#include "common/CliRunner.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/scene/Scene.h"

namespace {

using namespace sensorplan;
namespace fs = std::filesystem;

const fs::path kArms = fs::path(SENSORPLAN_DATA_DIR) / "arms";
const fs::path kPublished = kArms / "published" / "example-robot-data";
const fs::path kBullet = kArms / "published" / "bullet3";

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// @p scene's text without its allowed_contacts line, the URDF (and SRDF) named by absolute paths.
std::string withoutAllowedContacts(const fs::path& scene) {
    std::istringstream in(readText(scene));
    std::string out;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("allowed_contacts:", 0) == 0) continue;
        for (const std::string key : {"urdf: ", "srdf: "}) {
            const std::size_t at = line.find(key + "published/");
            if (at != std::string::npos) line.replace(at, key.size(), key + kArms.string() + "/");
        }
        out += line + "\n";
    }
    return out;
}

/// The bytes of the files in @p folder together.
std::uintmax_t folderBytes(const fs::path& folder) {
    std::uintmax_t bytes = 0;
    for (const auto& e : fs::directory_iterator(folder)) bytes += fs::file_size(e.path());
    return bytes;
}

class PublishedArm : public ::testing::TestWithParam<const char*> {};

// Setup: each published-arm scene, loaded as written and without its allowed_contacts line. Expect
// a free start as written, and without the allowed contact a start whose base touches the table.
TEST_P(PublishedArm, LoadsAndStandsOnItsTableThroughAnAllowedContact) {
    const fs::path path = kArms / (std::string(GetParam()) + ".yaml");
    const Scene scene = Scene::load(path.string());
    EXPECT_TRUE(scene.world().stateValid(scene.start()));
    // Without the allowed contact its base is in the table.
    SceneLoadOptions lenient;
    lenient.requireFreeStart = false;
    const Scene bare = Scene::fromYaml(withoutAllowedContacts(path), path.string(), lenient);
    ASSERT_TRUE(bare.startProblem());
    EXPECT_NE(bare.startProblem()->find("touches obstacle \"table\""), std::string::npos) << *bare.startProblem();
    EXPECT_TRUE(scene.warnings().empty()) << scene.warnings().front();
}

const auto kPublishedScenes = ::testing::Values("panda-published-table", "ur5-published-bins",
                                                "kinova-published-table-bin", "kuka-published-table-shelf");

/// A test name from scene names and planners: letters, digits and underscores only.
std::string testName(std::string text) {
    for (char& c : text)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return text;
}

INSTANTIATE_TEST_SUITE_P(Published, PublishedArm, kPublishedScenes,
                         [](const auto& info) { return testName(info.param); });

class PublishedArmPlan : public ::testing::TestWithParam<std::tuple<const char*, const char*>> {};

// Setup: each published-arm scene planned by OSP, PDFS and RRTConnect (10 s, seed 1). Expect the goal
// reached, with a trajectory from the written start (the CLI checks every path it returns).
TEST_P(PublishedArmPlan, ReachesTheGoal) {
    const auto& [name, planner] = GetParam();
    const fs::path path = kArms / (std::string(name) + ".yaml");
    const auto run = sensorplan::test::runCli(
        {"plan", "--scene", path.string(), "--planner", planner, "--seed", "1", "--time", "10", "--json"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const nlohmann::json j = sensorplan::test::jsonOutput(run);
    EXPECT_TRUE(j["reached"].get<bool>()) << j.dump();
    ASSERT_FALSE(j["trajectory"].empty());
    EXPECT_EQ(j["trajectory"].front().size(), j["joint_names"].size());
}

INSTANTIATE_TEST_SUITE_P(Published, PublishedArmPlan,
                         ::testing::Combine(kPublishedScenes, ::testing::Values("OSP", "PDFS", "RRTConnect")),
                         [](const auto& info) {
                             return testName(std::string(std::get<0>(info.param)) + "_" + std::get<1>(info.param));
                         });

// Setup: kinova.urdf as example-robot-data publishes it. Expect its fixed joints' zero axes (which
// urdfdom accepts, so the load above proves sensorplan does too) and every robot's bundled collision
// meshes within the 1 MB budget (environments/arms/published/*/README.md say how they were made).
GTEST_TEST(PublishedArms, KeepTheKinovasZeroAxesAndEveryRobotsMeshesUnderAMegabyte) {
    const fs::path kinova = kPublished / "robots" / "kinova_description";
    EXPECT_NE(readText(kinova / "robots" / "kinova.urdf").find("<axis xyz=\"0 0 0\"/>"), std::string::npos);
    for (const fs::path& meshes :
         {kinova / "meshes", kPublished / "robots" / "ur_description" / "meshes" / "ur5" / "collision",
          kBullet / "data" / "kuka_iiwa" / "meshes"}) {
        SCOPED_TRACE(meshes.string());
        EXPECT_GT(folderBytes(meshes), 0u);
        EXPECT_LT(folderBytes(meshes), 1000000u);
    }
}

GTEST_TEST(PublishedArms, CarryTheirLicences) {
    EXPECT_NE(readText(kPublished / "LICENSE").find("BSD 3-Clause License"), std::string::npos);
    EXPECT_NE(readText(kPublished / "robots" / "panda_description" / "LICENSE").find("Apache License"),
              std::string::npos);
    EXPECT_NE(readText(kPublished / "robots" / "ur_description" / "README.md").find("license: BSD"), std::string::npos);
    const std::string kinova = readText(kPublished / "robots" / "kinova_description" / "README.md");
    EXPECT_NE(kinova.find("license: BSD"), std::string::npos);
    EXPECT_NE(kinova.find("decimate_mesh.py"), std::string::npos) << "says what was done to the meshes";
    EXPECT_NE(readText(kBullet / "LICENSE.txt").find("zlib license"), std::string::npos);
    EXPECT_NE(
        readText(kBullet / "data" / "kuka_iiwa" / "license.txt").find("Redistribution and use in source and binary"),
        std::string::npos);
}

}  // namespace
