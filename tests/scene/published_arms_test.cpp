// The published arm descriptions bundled in environments/arms/published (example-robot-data's Panda,
// panda_collision.urdf, and UR5, ur5_joint_limited_robot.urdf with its STL collision meshes) load
// as ROS loads them, with their licence files beside them; each stands on its table through an
// allowed contact, and plans (issue 27 item 8).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/CliJson.h"
#include "common/CliRunner.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/scene/Scene.h"

namespace {

using namespace sensorplan;
namespace fs = std::filesystem;

const fs::path kArms = fs::path(SENSORPLAN_DATA_DIR) / "arms";
const fs::path kPublished = kArms / "published" / "example-robot-data";

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// @p scene's text without its allowed_contacts line, the URDF named by its absolute path.
std::string withoutAllowedContacts(const fs::path& scene) {
    std::istringstream in(readText(scene));
    std::string out;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("allowed_contacts:", 0) == 0) continue;
        const std::size_t at = line.find("urdf: published/");
        if (at != std::string::npos) line.replace(at, 6, "urdf: " + (kArms.string() + "/"));
        out += line + "\n";
    }
    return out;
}

class PublishedArm : public ::testing::TestWithParam<const char*> {};

TEST_P(PublishedArm, LoadsStandsOnItsTableThroughAnAllowedContactAndPlans) {
    const fs::path path = kArms / (std::string(GetParam()) + ".yaml");
    const Scene scene = Scene::load(path.string());
    EXPECT_TRUE(scene.world().stateValid(scene.start()));
    // Without the allowed contact its base is in the table.
    SceneLoadOptions lenient;
    lenient.requireFreeStart = false;
    const Scene bare = Scene::fromYaml(withoutAllowedContacts(path), path.string(), lenient);
    ASSERT_TRUE(bare.startProblem());
    EXPECT_NE(bare.startProblem()->find("touches obstacle \"table\""), std::string::npos) << *bare.startProblem();
    // OSP reaches its goal (the CLI checks the path it returns).
    const nlohmann::json j =
        sensorplan::test::jsonOutput(sensorplan::test::runCli({"plan", "--scene", path.string(), "--json"}));
    EXPECT_TRUE(j["reached"].get<bool>()) << j.dump();
}

INSTANTIATE_TEST_SUITE_P(ExampleRobotData, PublishedArm,
                         ::testing::Values("panda-published-table", "ur5-published-bins"));

GTEST_TEST(PublishedArms, CarryTheirLicences) {
    EXPECT_NE(readText(kPublished / "LICENSE").find("BSD 3-Clause License"), std::string::npos);
    EXPECT_NE(readText(kPublished / "robots" / "panda_description" / "LICENSE").find("Apache License"),
              std::string::npos);
    EXPECT_NE(readText(kPublished / "robots" / "ur_description" / "README.md").find("license: BSD"), std::string::npos);
}

}  // namespace
