// URDFs as ROS reads them (issue 27): a fixed joint's axis is not checked, xacro files are refused
// naming xacro, ROS_PACKAGE_PATH is crawled for package.xml names; and allowed contacts between a
// link and a scene object (allowed_contacts, an SRDF pair naming an obstacle).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common/CliRunner.h"
#include "common/ScratchDir.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/scene/Scene.h"

namespace {

using namespace sensorplan;
namespace fs = std::filesystem;

const fs::path kUrdfData = fs::path(SENSORPLAN_SOURCE_DIR) / "tests" / "data" / "urdf";

using sensorplan::test::readWhole;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "\"" << from << "\" not in the text";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

/// Sets environment variable @p name to @p value ("" unsets it) for the object's life.
class EnvVar {
  public:
    EnvVar(std::string name, const std::string& value) : name_(std::move(name)) {
        if (const char* old = std::getenv(name_.c_str())) old_ = old;
        if (value.empty())
            ::unsetenv(name_.c_str());
        else
            ::setenv(name_.c_str(), value.c_str(), 1);
    }
    ~EnvVar() {
        if (old_)
            ::setenv(name_.c_str(), old_->c_str(), 1);
        else
            ::unsetenv(name_.c_str());
    }

  private:
    std::string name_;
    std::optional<std::string> old_;
};

class UrdfAsRos : public ::testing::Test {
  protected:
    void SetUp() override { scratch_ = std::make_unique<sensorplan::testing::ScratchDir>("urdf-ros"); }

    fs::path file(const std::string& name, const std::string& text) {
        const fs::path p = scratch_->path() / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }

    /// A scene for @p urdf (chain base_link -> @p tip), with @p arm more arm keys and @p rest more
    /// top-level lines.
    std::string scene(const fs::path& urdf, const std::string& arm = "", const std::string& rest = "",
                      const std::string& tip = "tool", const std::string& start = "[0, 0, 0]") {
        const std::string text = "arm: {type: urdf, urdf: '" + urdf.string() +
                                 "', base_link: base_link, tip_link: " + tip + (arm.empty() ? "" : ", " + arm) +
                                 "}\n"
                                 "task_grid: {center: [0, 0], cells: [4, 4], cell_size: 1}\n"
                                 "graph: {type: lattice, steps: 13}\n"
                                 "start: " +
                                 start + "\n" + rest;
        return file("scene" + std::to_string(count_++) + ".yaml", text).string();
    }

    static SceneLoadOptions lenient() {
        SceneLoadOptions o;
        o.requireFreeStart = false;
        return o;
    }

    static std::string errorOf(const std::string& scene) {
        try {
            Scene::load(scene);
        } catch (const InputError& e) {
            return e.what();
        }
        ADD_FAILURE() << "no error for " << scene;
        return "";
    }

    std::unique_ptr<sensorplan::testing::ScratchDir> scratch_;
    int count_ = 0;
};

#define EXPECT_HAS(text, part) \
    EXPECT_NE((text).find(part), std::string::npos) << "\"" << (part) << "\" not in: " << (text)

// ---- item 1: what urdfdom reads

TEST_F(UrdfAsRos, AFixedJointsZeroAxisIsIgnoredAsUrdfdomIgnoresIt) {
    // Kinova's descriptions write <axis xyz="0 0 0"/> on fixed joints.
    const fs::path urdf =
        file("zero-axis.urdf", replaced(readWhole(kUrdfData / "planar3.urdf"), "<child link=\"flange\"/>",
                                        "<child link=\"flange\"/>\n    <axis xyz=\"0 0 0\"/>"));
    const Scene s = Scene::load(scene(urdf));
    EXPECT_EQ(s.dof(), 3);
    // On a joint that moves it is still refused.
    const fs::path moving = file("zero-axis-moving.urdf", replaced(readWhole(kUrdfData / "planar3.urdf"),
                                                                   "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 0\"/>"));
    const std::string e = errorOf(scene(moving));
    EXPECT_HAS(e, "joint \"j1\" <axis> xyz: the axis has zero length");
}

TEST_F(UrdfAsRos, AXacroFileIsRefusedSayingHowToExpandIt) {
    const std::string text = readWhole(kUrdfData / "planar3.urdf");
    const std::string byName = errorOf(scene(file("arm.urdf.xacro", text)));
    EXPECT_HAS(byName, "arm.urdf.xacro: this is a xacro file (its name ends in .xacro)");
    EXPECT_HAS(byName, "`xacro arm.urdf.xacro > arm.urdf`");
    const fs::path withMacro =
        file("macro.urdf", replaced(text, "<robot name=\"planar3\">",
                                    "<robot name=\"planar3\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n"
                                    "  <xacro:include filename=\"more.xacro\"/>"));
    const std::string byElement = errorOf(scene(withMacro));
    EXPECT_HAS(byElement, "macro.urdf:6: this is a xacro file (it has a <xacro:include> element)");
    EXPECT_HAS(byElement, "`xacro macro.urdf > macro-expanded.urdf`");
    // An expanded file that kept the namespace declaration is a URDF (kinova.urdf).
    const fs::path expanded = file("expanded.urdf", replaced(text, "<robot name=\"planar3\">",
                                                             "<robot name=\"planar3\" "
                                                             "xmlns:xacro=\"http://www.ros.org/wiki/xacro\">"));
    EXPECT_EQ(Scene::load(scene(expanded)).dof(), 3);
}

TEST_F(UrdfAsRos, RosPackagePathIsCrawledForAPackageXmlOfThatName) {
    // A catkin workspace: ws/src/meshes_pkg/package.xml names sp_test_pkg (the folder's name differs).
    const EnvVar sensorplanPath("SENSORPLAN_PACKAGE_PATH", "");
    const fs::path ws = scratch_->path() / "ws";
    fs::create_directories(ws / "src" / "other" / "nested");
    file("ws/src/other/package.xml", "<package format=\"2\"><name>other</name></package>\n");
    fs::copy(kUrdfData / "packages" / "sp_test_pkg", ws / "src" / "meshes_pkg", fs::copy_options::recursive);
    fs::create_directories(ws / "src" / "ignored" / "sp_test_pkg");
    file("ws/src/ignored/CATKIN_IGNORE", "");
    const fs::path urdf = kUrdfData / "pkg_arm.urdf";
    {
        const EnvVar ros("ROS_PACKAGE_PATH", "/nonexistent:" + ws.string());
        const Scene s = Scene::load(scene(urdf, "", "", "link1", "[0]"));
        EXPECT_EQ(s.dof(), 1);
    }
    const EnvVar none("ROS_PACKAGE_PATH", "");
    const std::string e = errorOf(scene(urdf, "", "", "link1", "[0]"));
    EXPECT_HAS(e, "unknown package \"sp_test_pkg\"");
    EXPECT_HAS(e, "ROS_PACKAGE_PATH is not set");
    const EnvVar elsewhere("ROS_PACKAGE_PATH", (ws / "src" / "ignored").string());
    EXPECT_HAS(errorOf(scene(urdf, "", "", "link1", "[0]")), "no package.xml naming sp_test_pkg on ROS_PACKAGE_PATH");
}

// Setup: the scene and its URDF in the working folder, named without a folder ("scene.yaml",
// "pkg_arm.urdf"), no package path set. Expect the error to list the folder searched once, as ".": it
// said "(searched ., )", the URDF's folder an empty name.
TEST_F(UrdfAsRos, AnUnknownPackageNamesTheWorkingFolderAsDot) {
    const EnvVar sensorplanPath("SENSORPLAN_PACKAGE_PATH", "");
    const EnvVar ros("ROS_PACKAGE_PATH", "");
    fs::copy(kUrdfData / "pkg_arm.urdf", scratch_->path() / "pkg_arm.urdf");
    fs::rename(scene("pkg_arm.urdf", "", "", "link1", "[0]"), scratch_->path() / "scene.yaml");
    const fs::path before = fs::current_path();
    fs::current_path(scratch_->path());
    const std::string e = errorOf("scene.yaml");
    fs::current_path(before);
    EXPECT_HAS(e, "unknown package \"sp_test_pkg\"");
    EXPECT_HAS(e, "(searched .)");
}

// ---- item 2: allowed contacts

/// planar3's pedestal (z -0.5..-0.1) stands on a floor (top at -0.45); a post at x 3.05..3.15 touches
/// the flange sphere (radius 0.06 at x = 3) but not link3's box (up to x = 3).
const std::string kFloorAndPost =
    "obstacles:\n"
    "  - {type: box, name: floor, size: [8, 8, 0.1], xyz: [0, 0, -0.5]}\n"
    "  - {type: box, name: post, size: [0.1, 0.4, 1], xyz: [3.1, 0, 0]}\n";

TEST_F(UrdfAsRos, AllowedContactsLetALinkTouchAnObject) {
    const fs::path urdf = kUrdfData / "planar3.urdf";
    EXPECT_HAS(errorOf(scene(urdf, "", kFloorAndPost)), "base_link touches obstacle \"floor\"");
    EXPECT_HAS(errorOf(scene(urdf, "", kFloorAndPost + "allowed_contacts: [[base_link, floor]]\n")),
               "flange touches obstacle \"post\"");
    const Scene s =
        Scene::load(scene(urdf, "", kFloorAndPost + "allowed_contacts: [[base_link, floor], [flange, post]]\n"));
    EXPECT_TRUE(s.world().stateValid(s.start()));
    // The flange (behind a fixed joint) may touch the post; link3, on the same moving link, may not.
    const Eigen::VectorXd bent = (Eigen::VectorXd(3) << 0, 0, 0.2).finished();
    const std::optional<Contact> c = s.world().contact(Eigen::VectorXd::Zero(3));
    EXPECT_FALSE(c);
    const Scene link3Only = Scene::load(
        scene(urdf, "", kFloorAndPost + "allowed_contacts: [[base_link, floor], [link3, post]]\n"), lenient());
    ASSERT_TRUE(link3Only.startProblem());
    EXPECT_HAS(*link3Only.startProblem(), "flange touches obstacle \"post\"");
    // Motions honour them too: turning the flange away from the post and back is free.
    EXPECT_TRUE(s.world().motionFree(Eigen::VectorXd::Zero(3), bent, s.resolution()));
}

TEST_F(UrdfAsRos, AnSrdfPairOfALinkAndASceneObjectIsAnAllowedContact) {
    const fs::path srdf = file("floor.srdf",
                               "<?xml version=\"1.0\"?>\n<robot name=\"planar3\">\n"
                               "  <disable_collisions link1=\"floor\" link2=\"base_link\" reason=\"Adjacent\"/>\n"
                               "  <disable_collisions link1=\"flange\" link2=\"post\"/>\n</robot>\n");
    const Scene s = Scene::load(scene(kUrdfData / "planar3.urdf", "srdf: '" + srdf.string() + "'", kFloorAndPost));
    EXPECT_TRUE(s.world().stateValid(s.start()));
    // A name that is neither a link nor an obstacle is still an error, at the SRDF's line.
    const fs::path typo = file("typo.srdf",
                               "<?xml version=\"1.0\"?>\n<robot name=\"planar3\">\n"
                               "  <disable_collisions link1=\"flor\" link2=\"base_link\"/>\n</robot>\n");
    const std::string e = errorOf(scene(kUrdfData / "planar3.urdf", "srdf: '" + typo.string() + "'", kFloorAndPost));
    EXPECT_HAS(e, typo.string() + ":3");
    EXPECT_HAS(e, "no link \"flor\" in ");
    EXPECT_HAS(e, "nor an obstacle named \"flor\" in the scene (its obstacles: floor, post)");
}

TEST_F(UrdfAsRos, AllowedContactsNamingNothingAreErrors) {
    const fs::path urdf = kUrdfData / "planar3.urdf";
    const std::string link = errorOf(scene(urdf, "", kFloorAndPost + "allowed_contacts: [[pedestal, floor]]\n"));
    EXPECT_HAS(link, "allowed_contacts[0][0]: no link \"pedestal\" on the arm");
    EXPECT_HAS(link, "base_link, flange, link1, link2, link3, tool");
    const std::string object = errorOf(scene(urdf, "", kFloorAndPost + "allowed_contacts: [[base_link, flor]]\n"));
    EXPECT_HAS(object, "allowed_contacts[0][1]: no obstacle named \"flor\" in the scene (its obstacles: floor, post)");
    EXPECT_HAS(errorOf(scene(urdf, "", kFloorAndPost + "allowed_contacts: [base_link, floor]\n")),
               "allowed_contacts[0]");
}

GTEST_TEST(AllowedContactsYaml, AYamlArmNamesItsLinks) {
    // The planar arm of the scene files: links named link1, link2 by default.
    const std::string text =
        "arm:\n  type: planar\n  links:\n"
        "    - {length: 5, limits: [-2.0944, 2.0944], geometry: [{type: capsule, radius: 0.2}]}\n"
        "    - {length: 5, limits: [-2.0944, 2.0944], geometry: [{type: capsule, radius: 0.2}]}\n"
        "obstacles:\n  - {type: box, name: block, size: [1, 1, 2], xyz: [7, 0, 0]}\n"
        "task_grid: {center: [0, 0], cells: [20, 20], cell_size: 1}\ngraph: {type: sheets}\n"
        "motion: {resolution: 0.02}\nstart: [0, 0]\n";
    SceneLoadOptions lenient;
    lenient.requireFreeStart = false;
    EXPECT_TRUE(Scene::fromYaml(text, "planar.yaml", lenient).startProblem());
    const Scene allowed = Scene::fromYaml(text + "allowed_contacts: [[link2, block]]\n", "planar.yaml");
    EXPECT_FALSE(allowed.startProblem());
    try {
        Scene::fromYaml(text + "allowed_contacts: [[link3, block]]\n", "planar.yaml");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_HAS(std::string(e.what()), "no link \"link3\" on the arm (its links: link1, link2)");
    }
}

}  // namespace
