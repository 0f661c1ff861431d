// arm: {type: urdf}: the chain walk (every joint and geometry type, fixed joints folded), FK against the
// same arm written as a YAML serial chain, SRDF and disabled_collisions, package:// meshes, and every
// bad-URDF case as an InputError naming the file, the element and the value.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <set>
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

void writeText(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

/// @p text with its one occurrence of @p from replaced by @p to.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "\"" << from << "\" not in the text";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

double frameError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

/// A value inside @p l (continuous joints: a few turns either way).
double randomValue(const JointLimits& l, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    return l.continuous ? -10.0 + 20.0 * u(rng) : l.lo + (l.hi - l.lo) * u(rng);
}

const LinkShape* shapeNamed(const ArmCollisionModel& arm, const std::string& name) {
    for (const LinkShape& s : arm.shapes())
        if (s.name == name) return &s;
    return nullptr;
}

Eigen::Isometry3d pose(const Eigen::Vector3d& xyz, const Eigen::Matrix3d& r) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = r;
    t.translation() = xyz;
    return t;
}

Eigen::Matrix3d rot(double angle, const Eigen::Vector3d& axis) {
    return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

GTEST_TEST(UrdfArm, ForwardKinematicsEqualsTheSameArmWrittenAsASerialChain) {
    const Scene urdf = Scene::load((kUrdfData / "arm.yaml").string());
    const Scene yaml = Scene::load((kUrdfData / "arm_serial.yaml").string());
    ASSERT_EQ(urdf.dof(), 4);
    ASSERT_EQ(yaml.dof(), 4);
    EXPECT_EQ(urdf.armType(), ArmType::Serial);
    EXPECT_EQ(urdf.jointNames(), yaml.jointNames());
    std::mt19937 rng(11);
    double worst = 0.0;
    for (int trial = 0; trial < 500; ++trial) {
        Eigen::VectorXd q(4);
        for (int i = 0; i < 4; ++i) q[i] = randomValue(urdf.limits()[static_cast<std::size_t>(i)], rng);
        const std::vector<Eigen::Isometry3d> a = urdf.chain().linkFrames(q), b = yaml.chain().linkFrames(q);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, frameError(a[i], b[i]));
        worst = std::max(worst, frameError(urdf.chain().endEffector(q), yaml.chain().endEffector(q)));
        worst = std::max(worst, (urdf.toolPoint(q) - yaml.toolPoint(q)).cwiseAbs().maxCoeff());
        // The collision model's frames: the base link (fixed at the scene's base), then the chain's.
        const LinkFrames model = urdf.world().arm().linkFrames(q);
        ASSERT_EQ(model.size(), a.size() + 1);
        worst = std::max(worst, frameError(model[0], urdf.chain().base()));
        for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, frameError(model[i + 1], a[i]));
    }
    EXPECT_LT(worst, 1e-9);
}

GTEST_TEST(UrdfArm, EveryJointTypeBecomesAJointOfTheChain) {
    const Scene scene = Scene::load((kUrdfData / "arm.yaml").string());
    EXPECT_EQ(scene.jointNames(), (std::vector<std::string>{"shoulder", "elbow", "slide", "twist"}));
    const std::vector<Joint>& j = scene.chain().joints();
    ASSERT_EQ(j.size(), 4u);
    EXPECT_EQ(j[0].type, JointType::Revolute);
    EXPECT_FALSE(j[0].limits.continuous);
    EXPECT_DOUBLE_EQ(j[0].limits.lo, -2.5);
    EXPECT_DOUBLE_EQ(j[0].limits.hi, 2.5);
    EXPECT_EQ(j[1].type, JointType::Revolute);  // continuous
    EXPECT_TRUE(j[1].limits.continuous);
    EXPECT_EQ(j[2].type, JointType::Prismatic);
    EXPECT_DOUBLE_EQ(j[2].limits.lo, 0.0);
    EXPECT_DOUBLE_EQ(j[2].limits.hi, 0.2);
    EXPECT_LT((j[3].axis - Eigen::Vector3d(0.3, 0.4, 0.5).normalized()).norm(), 1e-12);
    // Continuous joints wrap in the collision model; the others do not.
    EXPECT_EQ(scene.world().arm().wrap(), (std::vector<bool>{false, true, false, false}));
    // mount (fixed) is folded into the shoulder's origin, tool_joint into the tool.
    EXPECT_LT(frameError(j[0].origin, pose({0, 0, 0.3}, rot(0.3, Eigen::Vector3d::UnitZ()))), 1e-12);
    EXPECT_LT(frameError(scene.chain().tool(), pose({0, 0, 0.15}, rot(0.5, Eigen::Vector3d::UnitY()))), 1e-12);
}

GTEST_TEST(UrdfArm, EveryGeometryTypeLandsOnItsMovingLinkWithTheComposedPose) {
    const Scene scene = Scene::load((kUrdfData / "arm.yaml").string());
    const ArmCollisionModel& arm = scene.world().arm();
    EXPECT_EQ(arm.linkCount(), 5u);
    struct Expected {
        const char* name;
        std::size_t link;
    };
    // camera hangs off forearm but is not on the chain to tool0: it is left out.
    const std::vector<Expected> expected = {{"base_link", 0},   {"pedestal", 0}, {"upper_arm_tube", 1},
                                            {"upper_arm#2", 1}, {"forearm", 2},  {"wrist_housing", 2},
                                            {"carriage", 3},    {"hand", 4}};
    ASSERT_EQ(arm.shapes().size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(arm.shapes()[i].name, expected[i].name);
        EXPECT_EQ(arm.shapes()[i].link, expected[i].link) << expected[i].name;
    }
    EXPECT_EQ(shapeNamed(arm, "camera"), nullptr);

    const LinkShape& base = *shapeNamed(arm, "base_link");
    const auto* box = dynamic_cast<const fcl::Boxd*>(base.geometry.get());
    ASSERT_NE(box, nullptr);
    EXPECT_LT((box->side - Eigen::Vector3d(0.4, 0.4, 0.1)).norm(), 1e-12);
    EXPECT_LT(frameError(base.offset, pose({0, 0, 0.05}, Eigen::Matrix3d::Identity())), 1e-12);

    // pedestal: behind the fixed joint mount (z 0.1, yaw 0.3) on the base link.
    const LinkShape& pedestal = *shapeNamed(arm, "pedestal");
    const auto* cylinder = dynamic_cast<const fcl::Cylinderd*>(pedestal.geometry.get());
    ASSERT_NE(cylinder, nullptr);
    EXPECT_DOUBLE_EQ(cylinder->radius, 0.08);
    EXPECT_DOUBLE_EQ(cylinder->lz, 0.2);
    EXPECT_LT(frameError(pedestal.offset, pose({0, 0, 0.2}, rot(0.3, Eigen::Vector3d::UnitZ()))), 1e-12);

    const auto* sphere = dynamic_cast<const fcl::Sphered*>(shapeNamed(arm, "upper_arm#2")->geometry.get());
    ASSERT_NE(sphere, nullptr);
    EXPECT_DOUBLE_EQ(sphere->radius, 0.07);

    // wrist_housing: behind wrist_mount (x 0.3, roll pi/2) on the forearm; the cube scaled 0.1, 0.1, 0.2.
    const LinkShape& housing = *shapeNamed(arm, "wrist_housing");
    const Eigen::Matrix3d r = rot(M_PI / 2, Eigen::Vector3d::UnitX());
    EXPECT_LT(frameError(housing.offset, pose(Eigen::Vector3d(0.3, 0, 0) + r * Eigen::Vector3d(0, 0, 0.02),
                                              r * rot(0.5, Eigen::Vector3d::UnitZ()))),
              1e-12);
    const fcl::AABBd& box3 = housing.geometry->aabb_local;
    EXPECT_LT(((box3.max_ - box3.min_) - Eigen::Vector3d(0.1, 0.1, 0.2)).norm(), 1e-9);
}

GTEST_TEST(UrdfArm, PlanarThreeLinkSceneLoadsWithItsSrdf) {
    const Scene scene = Scene::load((kUrdfData / "planar3.yaml").string());
    EXPECT_EQ(scene.dof(), 3);
    EXPECT_EQ(scene.vertexCount(), 2197u);
    EXPECT_TRUE(scene.hasGoal());
    const ArmCollisionModel& arm = scene.world().arm();
    EXPECT_TRUE(arm.collisionAllowed(0, 2));   // the SRDF's base_link / link2
    EXPECT_FALSE(arm.collisionAllowed(1, 3));  // link1 / link3
    // flange and tool hang off link3 through fixed joints: the tool point is 1.05 m past joint j3.
    EXPECT_LT((scene.toolPoint(Eigen::Vector3d(0, 0, 0)) - Eigen::Vector3d(3.05, 0, 0)).norm(), 1e-12);
    EXPECT_EQ(shapeNamed(arm, "flange")->link, 3u);
}

// ---- self-collision and disabled pairs

class UrdfScenes : public ::testing::Test {
  protected:
    void SetUp() override { scratch_ = std::make_unique<sensorplan::testing::ScratchDir>("urdf-arm"); }

    /// A scene file in the scratch folder for the URDF @p urdf (absolute), chain base_link -> @p tip,
    /// @p extra more arm keys ("srdf: ..., " etc.).
    std::string sceneFor(const fs::path& urdf, const std::string& extra = "", const std::string& tip = "tool",
                         const std::string& start = "[0, 0, 0]") {
        const std::string text = "arm: {type: urdf, urdf: '" + urdf.string() +
                                 "', base_link: base_link, tip_link: " + tip + (extra.empty() ? "" : ", " + extra) +
                                 "}\n"
                                 "task_grid: {center: [0, 0], cells: [4, 4], cell_size: 1}\n"
                                 "graph: {type: lattice, steps: 3}\n"
                                 "start: " +
                                 start + "\n";
        const fs::path p = scratch_->path() / ("scene" + std::to_string(count_++) + ".yaml");
        writeText(p, text);
        return p.string();
    }

    /// planar3.urdf with @p from replaced by @p to, written to the scratch folder.
    fs::path planar3With(const std::string& from, const std::string& to) {
        const fs::path p = scratch_->path() / ("planar3-" + std::to_string(count_++) + ".urdf");
        writeText(p, replaced(readWhole(kUrdfData / "planar3.urdf"), from, to));
        return p;
    }

    fs::path file(const std::string& name, const std::string& text) {
        const fs::path p = scratch_->path() / name;
        writeText(p, text);
        return p;
    }

    /// Loading @p scene fails with an InputError whose message holds every one of @p parts.
    static void expectError(const std::string& scene, const std::vector<std::string>& parts) {
        try {
            Scene::load(scene);
            ADD_FAILURE() << "no error for " << scene;
        } catch (const InputError& e) {
            const std::string what = e.what();
            for (const std::string& part : parts)
                EXPECT_NE(what.find(part), std::string::npos) << "\"" << part << "\" missing from: " << what;
        }
    }

    std::unique_ptr<sensorplan::testing::ScratchDir> scratch_;
    int count_ = 0;
};

/// link3 folded back across link1 (link2 in between): a self-collision of non-adjacent links.
const Eigen::Vector3d kFolded(0.0, 2.6, 2.6);

TEST_F(UrdfScenes, FoldedArmTouchesItselfUnlessThePairIsDisabled) {
    const fs::path urdf = kUrdfData / "planar3.urdf";
    {
        const Scene scene = Scene::load(sceneFor(urdf, "self_collision: true"));
        const std::optional<Contact> c = scene.world().contact(Eigen::VectorXd(kFolded));
        ASSERT_TRUE(c.has_value());
        EXPECT_TRUE(c->self);
        EXPECT_EQ(std::set<std::string>({c->first, c->second}), std::set<std::string>({"link1", "link3"}));
    }
    {  // self_collision off (the default): links never touch one another
        const Scene scene = Scene::load(sceneFor(urdf));
        EXPECT_FALSE(scene.world().contact(Eigen::VectorXd(kFolded)).has_value());
    }
    {  // an SRDF disabling link3 / link1
        const fs::path srdf = file("pair.srdf",
                                   "<robot name=\"planar3\">\n"
                                   "  <disable_collisions link1=\"link3\" link2=\"link1\" reason=\"User\"/>\n"
                                   "</robot>\n");
        const Scene scene = Scene::load(sceneFor(urdf, "self_collision: true, srdf: '" + srdf.string() + "'"));
        EXPECT_FALSE(scene.world().contact(Eigen::VectorXd(kFolded)).has_value());
        EXPECT_TRUE(scene.world().arm().collisionAllowed(1, 3));
    }
    {  // an SRDF disabling another pair: the contact stays
        const Scene scene =
            Scene::load(sceneFor(urdf, "self_collision: true, srdf: '" + (kUrdfData / "planar3.srdf").string() + "'"));
        EXPECT_TRUE(scene.world().contact(Eigen::VectorXd(kFolded)).has_value());
    }
    {  // the scene's disabled_collisions; flange is fixed to link3, so it names link3's pairs
        const Scene scene = Scene::load(sceneFor(urdf, "self_collision: true, disabled_collisions: [[flange, link1]]"));
        EXPECT_FALSE(scene.world().contact(Eigen::VectorXd(kFolded)).has_value());
    }
    {  // pairs inside one rigid body (link3 and its flange) change nothing
        const Scene scene = Scene::load(sceneFor(urdf, "self_collision: true, disabled_collisions: [[flange, link3]]"));
        EXPECT_TRUE(scene.world().contact(Eigen::VectorXd(kFolded)).has_value());
    }
}

// ---- mesh paths

class PackagePath {
  public:
    explicit PackagePath(const std::string& value) {
        if (const char* old = std::getenv("SENSORPLAN_PACKAGE_PATH")) old_ = old;
        had_ = std::getenv("SENSORPLAN_PACKAGE_PATH") != nullptr;
        if (value.empty())
            ::unsetenv("SENSORPLAN_PACKAGE_PATH");
        else
            ::setenv("SENSORPLAN_PACKAGE_PATH", value.c_str(), 1);
    }
    ~PackagePath() {
        if (had_)
            ::setenv("SENSORPLAN_PACKAGE_PATH", old_.c_str(), 1);
        else
            ::unsetenv("SENSORPLAN_PACKAGE_PATH");
    }

  private:
    std::string old_;
    bool had_ = false;
};

TEST_F(UrdfScenes, PackageMeshesAreFoundThroughSensorplanPackagePath) {
    const fs::path urdf = kUrdfData / "pkg_arm.urdf";
    const std::string scene = sceneFor(urdf, "", "link1", "[0]");
    const fs::path packages = kUrdfData / "packages";
    for (const std::string& path :
         {packages.string(), "/nonexistent:" + packages.string(), (packages / "sp_test_pkg").string()}) {
        SCOPED_TRACE(path);
        const PackagePath env(path);
        const Scene s = Scene::load(scene);
        const LinkShape* mesh = shapeNamed(s.world().arm(), "link1");
        ASSERT_NE(mesh, nullptr);
        const fcl::AABBd& box = mesh->geometry->aabb_local;
        EXPECT_LT(((box.max_ - box.min_) - Eigen::Vector3d(1, 0.1, 0.1)).norm(), 1e-9);
    }
    const PackagePath none("");
    expectError(scene, {urdf.string(), "link \"link1\"", "unknown package \"sp_test_pkg\"",
                        "package://sp_test_pkg/meshes/cube.stl"});
}

TEST_F(UrdfScenes, PackageNextToTheSceneAndFileUrisAreFound) {
    const PackagePath none("");
    // The scene's folder holds sp_test_pkg/ (a copy of the package).
    fs::copy(kUrdfData / "packages" / "sp_test_pkg", scratch_->path() / "sp_test_pkg", fs::copy_options::recursive);
    EXPECT_NO_THROW(Scene::load(sceneFor(kUrdfData / "pkg_arm.urdf", "", "link1", "[0]")));
    // file://ABSOLUTE
    const std::string text = readWhole(kUrdfData / "pkg_arm.urdf");
    const fs::path urdf = file("file-uri.urdf", replaced(text, "package://sp_test_pkg/meshes/cube.stl",
                                                         "file://" + (kUrdfData / "meshes" / "cube.stl").string()));
    EXPECT_NO_THROW(Scene::load(sceneFor(urdf, "", "link1", "[0]")));
}

TEST_F(UrdfScenes, PackageAboveTheUrdfIsFound) {
    // NAME/urdf/robot.urdf with its meshes in NAME/meshes, the scene elsewhere, no package path.
    const PackagePath none("");
    const fs::path package = scratch_->path() / "sp_test_pkg";
    fs::copy(kUrdfData / "packages" / "sp_test_pkg", package, fs::copy_options::recursive);
    fs::create_directory(package / "urdf");
    fs::copy_file(kUrdfData / "pkg_arm.urdf", package / "urdf" / "pkg_arm.urdf");
    const std::string scene = sceneFor(package / "urdf" / "pkg_arm.urdf", "", "link1", "[0]");
    const fs::path elsewhere = scratch_->path() / "scenes";
    fs::create_directory(elsewhere);
    fs::rename(scene, elsewhere / "scene.yaml");
    EXPECT_NO_THROW(Scene::load((elsewhere / "scene.yaml").string()));
}

// ---- bad URDFs: one test each

TEST_F(UrdfScenes, MissingUrdfFile) {
    expectError(sceneFor(scratch_->path() / "nothere.urdf"), {"arm.urdf", "cannot open the URDF file", "nothere.urdf"});
}

TEST_F(UrdfScenes, MalformedXml) {
    const fs::path urdf = file("broken.urdf", "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n");
    expectError(sceneFor(urdf), {urdf.string() + ":", "malformed XML"});
}

TEST_F(UrdfScenes, RootIsNotRobot) {
    const fs::path urdf = file("root.urdf", "<model name=\"x\"/>\n");
    expectError(sceneFor(urdf), {urdf.string() + ":1", "<model>", "expected <robot>"});
}

TEST_F(UrdfScenes, UrdfdomRefusal) {
    // A joint naming a link that does not exist: urdfdom's own message, with the file.
    const fs::path urdf = planar3With("<child link=\"link3\"/>", "<child link=\"link4\"/>");
    expectError(sceneFor(urdf), {urdf.string(), "urdfdom cannot read the model", "link4"});
}

TEST_F(UrdfScenes, BaseLinkMissing) {
    const std::string scene = sceneFor(kUrdfData / "planar3.urdf");
    writeText(scene, replaced(readWhole(scene), "base_link: base_link", "base_link: pedestal"));
    expectError(scene, {"arm.base_link", "no link \"pedestal\"", "planar3.urdf", "base_link, flange, link1"});
}

TEST_F(UrdfScenes, TipLinkMissing) {
    expectError(sceneFor(kUrdfData / "planar3.urdf", "", "gripper"),
                {"arm.tip_link", "no link \"gripper\"", "planar3.urdf"});
}

TEST_F(UrdfScenes, NoChainBetweenBaseAndTip) {
    const std::string scene = sceneFor(kUrdfData / "planar3.urdf", "", "link1");
    writeText(scene, replaced(readWhole(scene), "base_link: base_link", "base_link: link2"));
    expectError(scene, {"arm.tip_link", "no chain from base_link \"link2\" down to tip_link \"link1\"", "planar3.urdf",
                        "(base_link)"});
}

TEST_F(UrdfScenes, ChainWithoutMovingJoint) {
    const std::string scene = sceneFor(kUrdfData / "planar3.urdf", "", "tool");
    writeText(scene, replaced(readWhole(scene), "base_link: base_link", "base_link: link3"));
    expectError(scene, {"arm.tip_link", "from link3 to tool", "nothing moves"});
}

TEST_F(UrdfScenes, RevoluteJointWithoutLimit) {
    const fs::path urdf = planar3With("<limit lower=\"-3.1\" upper=\"3.1\" effort=\"1\" velocity=\"1\"/>", "");
    expectError(sceneFor(urdf), {urdf.string() + ":12", "joint \"j1\"", "revolute joint needs <limit", "no <limit>"});
}

TEST_F(UrdfScenes, RevoluteJointWithoutLower) {
    const fs::path urdf = planar3With("lower=\"-2.8\" upper=\"2.8\"", "upper=\"2.8\"");
    expectError(sceneFor(urdf), {urdf.string() + ":24", "joint \"j2\"", "<limit> has no lower"});
}

TEST_F(UrdfScenes, PrismaticJointWithoutUpper) {
    const fs::path urdf =
        planar3With("<joint name=\"j3\" type=\"revolute\">", "<joint name=\"j3\" type=\"prismatic\">");
    writeText(urdf,
              replaced(readWhole(urdf),
                       "<limit lower=\"-2.8\" upper=\"2.8\" effort=\"1\" velocity=\"1\"/>\n"
                       "  </joint>\n  <link name=\"link3\">",
                       "<limit lower=\"-0.5\" effort=\"1\" velocity=\"1\"/>\n  </joint>\n  <link name=\"link3\">"));
    expectError(sceneFor(urdf), {urdf.string(), "joint \"j3\"", "<limit> has no upper"});
}

TEST_F(UrdfScenes, LimitsInTheWrongOrder) {
    const fs::path urdf = planar3With("lower=\"-2.8\" upper=\"2.8\"", "lower=\"1\" upper=\"-1\"");
    expectError(sceneFor(urdf), {urdf.string(), "joint \"j2\"", "lower 1 must be below upper -1"});
}

TEST_F(UrdfScenes, FloatingJointOnTheChain) {
    const fs::path urdf = planar3With("<joint name=\"j2\" type=\"revolute\">", "<joint name=\"j2\" type=\"floating\">");
    expectError(sceneFor(urdf), {urdf.string(), "joint \"j2\"", "type floating is not supported"});
}

TEST_F(UrdfScenes, PlanarJointOnTheChain) {
    const fs::path urdf = planar3With("<joint name=\"j2\" type=\"revolute\">", "<joint name=\"j2\" type=\"planar\">");
    expectError(sceneFor(urdf), {urdf.string(), "joint \"j2\"", "type planar is not supported"});
}

TEST_F(UrdfScenes, MissingMesh) {
    const std::string text = readWhole(kUrdfData / "pkg_arm.urdf");
    const fs::path urdf =
        file("missing-mesh.urdf", replaced(text, "package://sp_test_pkg/meshes/cube.stl", "meshes/nothere.stl"));
    expectError(sceneFor(urdf, "", "link1", "[0]"),
                {urdf.string() + ":", "link \"link1\"", "mesh file \"meshes/nothere.stl\" not found"});
}

TEST_F(UrdfScenes, UnknownPackage) {
    const PackagePath env((kUrdfData / "packages").string());
    const std::string text = readWhole(kUrdfData / "pkg_arm.urdf");
    const fs::path urdf =
        file("unknown-package.urdf", replaced(text, "package://sp_test_pkg/", "package://no_such_pkg/"));
    expectError(sceneFor(urdf, "", "link1", "[0]"), {urdf.string(), "link \"link1\"", "unknown package \"no_such_pkg\"",
                                                     (kUrdfData / "packages").string()});
}

TEST_F(UrdfScenes, SrdfNamingAnUnknownLink) {
    const fs::path srdf = file("bad.srdf",
                               "<robot name=\"planar3\">\n  <disable_collisions link1=\"link1\" "
                               "link2=\"finger\"/>\n</robot>\n");
    expectError(sceneFor(kUrdfData / "planar3.urdf", "srdf: '" + srdf.string() + "'"),
                {srdf.string() + ":2", "no link \"finger\"", "planar3.urdf"});
}

TEST_F(UrdfScenes, SrdfMissing) {
    expectError(sceneFor(kUrdfData / "planar3.urdf", "srdf: nothere.srdf"),
                {"arm.srdf", "cannot open the SRDF file", "nothere.srdf"});
}

TEST_F(UrdfScenes, DisabledCollisionsNamingAnUnknownLink) {
    expectError(sceneFor(kUrdfData / "planar3.urdf", "disabled_collisions: [[link1, elbow]]"),
                {"arm.disabled_collisions[0]", "no link \"elbow\""});
}

TEST_F(UrdfScenes, TheCliExitsWithCode2) {
    const fs::path urdf = planar3With("<joint name=\"j2\" type=\"revolute\">", "<joint name=\"j2\" type=\"floating\">");
    const test::CliRun r = test::runCli({"plan", "--scene", sceneFor(urdf)});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("joint \"j2\": type floating is not supported"), std::string::npos) << r.err;
}

GTEST_TEST(UrdfCli, PlanRunsEndToEnd) {
    const test::CliRun r = test::runCli({"plan", "--scene", (kUrdfData / "planar3.yaml").string(), "--json"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"reached\":true"), std::string::npos) << r.out;
}

}  // namespace
