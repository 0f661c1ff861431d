// Tools and pose goals (issue 27 items 3 and 4): arm.tool's geometry moves with its link and is
// sensed like the arm's own; its tip is the task point; goal orientations and tolerances choose the
// goal vertices; cover.orientation chooses the cells a vertex cleans; SRDF states as start and goal.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "common/CliJson.h"
#include "common/CliRunner.h"
#include "common/ScratchDir.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/scene/Scene.h"

namespace {

using namespace sensorplan;
namespace fs = std::filesystem;

const fs::path kPlanar3 = fs::path(SENSORPLAN_SOURCE_DIR) / "tests" / "data" / "urdf" / "planar3.urdf";
const fs::path kWipe = fs::path(SENSORPLAN_SOURCE_DIR) / "environments" / "arms" / "ur5-wipe-table.yaml";

#define EXPECT_HAS(text, part) \
    EXPECT_NE((text).find(part), std::string::npos) << "\"" << (part) << "\" not in: " << (text)

class ToolPoseGoal : public ::testing::Test {
  protected:
    void SetUp() override { scratch_ = std::make_unique<sensorplan::testing::ScratchDir>("tool-goal"); }

    fs::path file(const std::string& name, const std::string& text) {
        const fs::path p = scratch_->path() / name;
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }

    /// planar3.urdf (three 1 m links about z, tip_link tool at x = 3.05 when stretched) with @p arm
    /// more arm keys and @p rest more top-level lines.
    std::string scene(const std::string& arm, const std::string& rest = "", const std::string& start = "[0, 0, 1]") {
        return file("scene" + std::to_string(count_++) + ".yaml",
                    "arm: {type: urdf, urdf: '" + kPlanar3.string() + "', base_link: base_link, tip_link: tool" +
                        (arm.empty() ? "" : ", " + arm) +
                        "}\n"
                        "task_grid: {center: [0, 0], cells: [8, 8], cell_size: 1}\n"
                        "graph: {type: lattice, steps: 13}\n"
                        "start: " +
                        start + "\n" + rest)
            .string();
    }

    static SceneLoadOptions lenient() {
        SceneLoadOptions o;
        o.requireFreeStart = false;
        return o;
    }

    static std::string errorOf(const std::string& path) {
        try {
            Scene::load(path);
        } catch (const InputError& e) {
            return e.what();
        }
        ADD_FAILURE() << "no error for " << path;
        return "";
    }

    std::unique_ptr<sensorplan::testing::ScratchDir> scratch_;
    int count_ = 0;
};

const std::string kBlockAhead = "obstacles: [{type: box, name: block, size: [0.1, 0.1, 0.1], xyz: [3.4, 0, 0]}]\n";

TEST_F(ToolPoseGoal, ToolGeometryCollidesWhereTheBareArmIsFree) {
    const Eigen::VectorXd stretched = Eigen::Vector3d(0, 0, 0);
    const Scene bare = Scene::load(scene("", kBlockAhead), lenient());
    EXPECT_TRUE(bare.world().stateValid(stretched));
    // A brush 0.1 m in radius, 0.3 m ahead of the tool link: it reaches x = 3.45, into the block.
    const Scene brushed = Scene::load(
        scene("tool: {name: brush, geometry: [{type: sphere, radius: 0.1, xyz: [0.3, 0, 0]}]}", kBlockAhead),
        lenient());
    const std::optional<Contact> c = brushed.world().contact(stretched);
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(c->first, "brush");
    EXPECT_EQ(c->second, "block");
    EXPECT_EQ(brushed.shapeLinks().back(), "brush");
    // The one free-motion definition senses it too: a motion into the stretched pose stops.
    MotionStop stop;
    EXPECT_FALSE(brushed.world().motionFree(brushed.start(), stretched, brushed.resolution(), &stop));
    EXPECT_EQ(stop.contact.first, "brush");
    EXPECT_TRUE(bare.world().motionFree(bare.start(), stretched, bare.resolution()));
    // It moves with its link: folded away, the brush is far from the block.
    EXPECT_TRUE(brushed.world().stateValid(Eigen::Vector3d(0, 0, 1.5)));
    // Its name is its own: planar3 has a link "tool", the default name.
    EXPECT_HAS(errorOf(scene("tool: {geometry: [{type: sphere, radius: 0.1}]}")),
               "arm.tool: the tool's name \"tool\" is a link of ");
}

TEST_F(ToolPoseGoal, AllowedContactsNameTheTool) {
    const Scene s = Scene::load(scene("tool: {name: brush, geometry: [{type: sphere, radius: 0.1, xyz: [0.3, 0, 0]}]}",
                                      kBlockAhead + "allowed_contacts: [[brush, block]]\n"),
                                lenient());
    EXPECT_TRUE(s.world().stateValid(Eigen::Vector3d(0, 0, 0)));
}

TEST_F(ToolPoseGoal, TheTipIsTheTaskPointAndTheToolFrameTheGoalsFrame) {
    const Scene s =
        Scene::load(scene("tool: {xyz: [0.1, 0, 0], rpy: [0, 0, 1.5707963267948966], tip: [0.2, 0, 0]}"), lenient());
    const Eigen::VectorXd stretched = Eigen::Vector3d(0, 0, 0);
    // The tool frame at x = 3.05 + 0.1, turned a quarter about z: its x axis, and the tip, point along y.
    const Eigen::Vector3d p = s.toolPoint(stretched);
    EXPECT_NEAR(p.x(), 3.15, 1e-9);
    EXPECT_NEAR(p.y(), 0.2, 1e-9);
    EXPECT_NEAR(p.z(), 0.0, 1e-9);
    const Eigen::Isometry3d frame = s.toolFrame(stretched);
    EXPECT_TRUE(frame.translation().isApprox(p, 1e-12));
    EXPECT_NEAR(frame.linear().col(0).y(), 1.0, 1e-9);
    // Without a tool the task point is tip_link's origin, as before.
    EXPECT_NEAR(Scene::load(scene(""), lenient()).toolPoint(stretched).x(), 3.05, 1e-9);
}

TEST_F(ToolPoseGoal, ASerialArmsToolKeepsItsPoseAndGainsATipAndGeometry) {
    const std::string text =
        "arm:\n"
        "  type: serial\n"
        "  joints:\n"
        "    - {axis: [0, 0, 1], limits: [-3, 3], geometry: [{type: capsule, radius: 0.05}]}\n"
        "    - {axis: [0, 0, 1], origin: {xyz: [1, 0, 0]}, limits: [-3, 3], geometry: [{type: capsule, radius: "
        "0.05}]}\n"
        "  tool: {xyz: [1, 0, 0], tip: [0, 0, -0.2], geometry: [{type: box, name: pad, size: [0.1, 0.1, 0.2], xyz: [0, "
        "0, -0.1]}]}\n"
        "task_grid: {center: [0, 0], cells: [6, 6], cell_size: 1, z: -0.2, height_tolerance: 0.01}\n"
        "graph: {type: lattice, steps: 13}\n"
        "start: [0, 1]\n";
    const Scene s = Scene::load(file("serial.yaml", text).string());
    const Eigen::Vector3d p = s.toolPoint(Eigen::Vector2d(0, 0));
    EXPECT_NEAR(p.x(), 2.0, 1e-9);
    EXPECT_NEAR(p.z(), -0.2, 1e-9);
    EXPECT_EQ(s.shapeLinks().back(), "tool");
    EXPECT_EQ(s.world().arm().shapes().back().name, "pad");
}

TEST_F(ToolPoseGoal, OrientationGoalVerticesAllMeetTheToleranceAndNoOtherVertexOfTheCellCounts) {
    const Scene s = Scene::load(kWipe.string());
    ASSERT_TRUE(s.goal().orientation.has_value());
    const ToolOrientation& o = *s.goal().orientation;
    EXPECT_EQ(o.kind, ToolOrientation::Kind::Axis);
    EXPECT_DOUBLE_EQ(o.angle, 0.1);
    const std::vector<VertexId>& goals = s.goalVertices();
    ASSERT_FALSE(goals.empty());
    const std::optional<std::size_t> cell = s.taskGrid().cellOf(s.goal().point);
    ASSERT_TRUE(cell.has_value());
    for (VertexId v : goals) {
        const Eigen::VectorXd q = s.configuration(v);
        EXPECT_GE(-s.toolFrame(q).linear().col(2).z(), std::cos(0.1)) << v;
        EXPECT_EQ(s.taskGrid().cellOf(s.toolPoint(q).head<2>()), cell) << v;
    }
    // Every vertex with the sponge in the goal cell but tilted beyond 0.1 rad is no goal.
    std::size_t tilted = 0;
    for (VertexId v = 0; v < s.graph().idBound(); ++v) {
        const Eigen::VectorXd q = s.configuration(v);
        const Eigen::Vector3d p = s.toolPoint(q);
        if (std::abs(p.z() - s.taskHeight()) > 0.03 || s.taskGrid().cellOf(p.head<2>()) != cell) continue;
        if (o.error(s.toolFrame(q).linear()) <= 0.1) continue;
        ++tilted;
        EXPECT_EQ(std::find(goals.begin(), goals.end(), v), goals.end()) << v;
    }
    EXPECT_GT(tilted, 0u);
}

TEST_F(ToolPoseGoal, CoverCellsCountOnlyConfigurationsWithTheSpongeLevel) {
    const Scene s = Scene::load(kWipe.string());
    ASSERT_TRUE(s.coverOrientation().has_value());
    std::size_t grouped = 0;
    for (VertexId v = 0; v < s.graph().idBound(); ++v) {
        if (!s.cell(v)) continue;
        ++grouped;
        EXPECT_LE(s.coverOrientation()->error(s.toolFrame(s.configuration(v)).linear()), 0.1) << v;
    }
    EXPECT_GT(grouped, 0u);
    EXPECT_GT(s.mappedCellCount(), 0u);
}

TEST_F(ToolPoseGoal, APositionToleranceIsABallAboutThePoint) {
    const Scene s = Scene::load(scene("", "goal: {point: [2, 1, 0], tolerance: {position: 0.3}}\n"));
    ASSERT_FALSE(s.goalVertices().empty());
    for (VertexId v : s.goalVertices())
        EXPECT_LE((s.toolPoint(s.configuration(v)) - Eigen::Vector3d(2, 1, 0)).norm(), 0.3) << v;
}

TEST_F(ToolPoseGoal, AnUnreachableOrientationSaysHowNearTheVerticesCame) {
    // planar3's tool z axis always points up.
    const std::string e =
        errorOf(scene("", "goal: {point: [2, 1], orientation: {axis: [1, 0, 0]}, tolerance: {angle: 0.1}}\n"));
    EXPECT_HAS(e, "goal.orientation: ");
    EXPECT_HAS(e, "but none within 0.1 rad of the orientation (the nearest is 1.571 rad off)");
}

TEST_F(ToolPoseGoal, SrdfStatesServeAsStartAndGoal) {
    const fs::path srdf =
        file("states.srdf",
             "<robot name=\"planar3\">\n"
             " <group_state name=\"ready\" group=\"arm\">\n"
             "  <joint name=\"j1\" value=\"0.5\"/><joint name=\"j2\" value=\"1\"/>"
             "<joint name=\"j3\" value=\"-1\"/><joint name=\"finger\" value=\"0.02\"/>\n"
             " </group_state>\n"
             " <group_state name=\"half\" group=\"arm\"><joint name=\"j1\" value=\"0\"/></group_state>\n"
             "</robot>\n");
    const std::string srdfKey = "srdf: '" + srdf.string() + "'";
    const Scene s = Scene::load(scene(srdfKey, "goal: {state: ready}\n", "ready"));
    EXPECT_TRUE(s.start().isApprox(Eigen::Vector3d(0.5, 1, -1)));
    EXPECT_EQ(s.goal().kind, SceneGoal::Kind::Joints);
    EXPECT_TRUE(s.goal().joints.isApprox(Eigen::Vector3d(0.5, 1, -1)));
    EXPECT_HAS(errorOf(scene(srdfKey, "", "rady")), "start: no SRDF state \"rady\" in ");
    EXPECT_HAS(errorOf(scene(srdfKey, "", "rady")), "(its group states: ready, half)");
    EXPECT_HAS(errorOf(scene(srdfKey, "", "half")),
               "states.srdf:5: <group_state>: group \"arm\" gives no value for joint j2");
    EXPECT_HAS(errorOf(scene("", "", "ready")), "start: \"ready\" is no joint list; a named state");
}

// The acceptance of issue 27's wipe-the-table scene: a pose goal reached by the sensor-based planners
// and by OMPL's through the same goal vertices (the CLI checks every path it returns), and the table
// cleaned with the sponge level.
class WipeTable : public ::testing::TestWithParam<const char*> {};

TEST_P(WipeTable, ThePoseGoalIsReached) {
    const nlohmann::json j = sensorplan::test::jsonOutput(
        sensorplan::test::runCli({"plan", "--scene", kWipe.string(), "--planner", GetParam(), "--json"}));
    EXPECT_TRUE(j["reached"].get<bool>()) << j.dump();
}

INSTANTIATE_TEST_SUITE_P(Planners, WipeTable, ::testing::Values("OSP", "PDFS", "RRTConnect"));

GTEST_TEST(WipeTableCover, CleansEveryReachableCellWithTheSpongeLevel) {
    const nlohmann::json j =
        sensorplan::test::jsonOutput(sensorplan::test::runCli({"cover", "--scene", kWipe.string(), "--json"}));
    EXPECT_GT(j["covered_cells"].get<int>(), 0) << j.dump();
    EXPECT_EQ(j["covered_cells"], j["reachable_cells"]) << j.dump();
}

}  // namespace
