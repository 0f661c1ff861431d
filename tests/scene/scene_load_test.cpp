// Loading the bundled scenes and the scene -> runtime mapping (vertex -> configuration -> task cell).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/BundledScenes.h"
#include "common/ScratchDir.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/scene/ArmSensor.h"
#include "sensorplan/scene/Scene.h"

namespace {

using namespace sensorplan;
namespace fs = std::filesystem;

const std::string kData = SENSORPLAN_DATA_DIR;

std::vector<std::string> bundledScenes() {
    std::vector<std::string> out;
    for (const fs::path& p : sensorplan::test::bundledScenes()) out.push_back(p.string());
    return out;
}

std::string bundled(const std::string& name) {
    return (fs::path(kData) / name).string();
}

GTEST_TEST(BundledScenes, TheRequiredScenesExist) {
    // The brief names them by what their file names contain.
    const std::vector<std::string> scenes = bundledScenes();
    for (const char* part : {"2link", "3link", "buckets", "conveyor", "6dof", "unreachable"}) {
        bool found = false;
        for (const std::string& s : scenes)
            found = found || fs::path(s).filename().string().find(part) != std::string::npos;
        EXPECT_TRUE(found) << "no bundled scene with \"" << part << "\" in its name";
    }
}

GTEST_TEST(BundledScenes, EveryOneLoadsWithAGoalAndAFreeStart) {
    const std::vector<std::string> scenes = bundledScenes();
    ASSERT_GE(scenes.size(), 6u);
    for (const std::string& path : scenes) {
        SCOPED_TRACE(path);
        const Scene scene = Scene::load(path);
        // The counters start at zero for the caller: loading's own checks are not reported.
        EXPECT_EQ(scene.world().counters().stateChecks, 0u);
        EXPECT_EQ(scene.world().counters().motionChecks, 0u);
        EXPECT_FALSE(scene.name().empty());
        EXPECT_TRUE(scene.hasGoal());
        EXPECT_GT(scene.vertexCount(), 0u);
        EXPECT_LE(scene.vertexCount(), Scene::kMaxGraphVertices);
        ASSERT_TRUE(scene.graph().isVertex(scene.startVertex()));
        EXPECT_TRUE(scene.world().stateValid(scene.start()));
        EXPECT_TRUE(scene.world().stateValid(scene.configuration(scene.startVertex())));
        EXPECT_FALSE(scene.goalVertices().empty());
        EXPECT_EQ(scene.goalConfigurations().size(), scene.goalVertices().size());
        EXPECT_GT(scene.mappedCellCount(), 0u);
        EXPECT_GT(scene.world().obstacleCount(), 0u);
        // Every bundled mesh sits where the arm can meet it.
        EXPECT_TRUE(scene.warnings().empty()) << scene.warnings().front();
    }
}

GTEST_TEST(BundledScenes, EveryVertexLiesInItsTaskCellAndInsideTheLimits) {
    // cell(v) must be the cell under the tool of configuration(v): IK (sheets) and FK agree, also for
    // the SCARA's yawed theta1 and the lattice's held joints.
    for (const std::string& path : bundledScenes()) {
        SCOPED_TRACE(path);
        const Scene scene = Scene::load(path);
        std::vector<VertexId> all;
        scene.graph().vertices(all);
        const std::size_t stride = std::max<std::size_t>(1, all.size() / 2000);
        for (std::size_t i = 0; i < all.size(); i += stride) {
            const Eigen::VectorXd q = scene.configuration(all[i]);
            ASSERT_EQ(q.size(), scene.dof());
            for (int j = 0; j < scene.dof(); ++j)
                EXPECT_TRUE(scene.limits()[static_cast<std::size_t>(j)].contains(q[j]));
            EXPECT_EQ(scene.cell(all[i]), scene.taskCell(q)) << scene.graph().describe(all[i]);
        }
        // Every goal vertex maps onto the goal cell (task-point goals).
        if (scene.goal().kind == SceneGoal::Kind::TaskPoint) {
            for (VertexId v : scene.goalVertices()) EXPECT_EQ(scene.cell(v), scene.goal().cell);
        }
    }
}

GTEST_TEST(BundledScenes, TheThesisTwoLinkArm) {
    // ch. 7.4.6: links 5 and 5, joints in [-2pi/3, 2pi/3], base at the centre of a 20 x 20 grid of
    // 1 m cells, the double-sheet graph (two sheets).
    const Scene scene = Scene::load(bundled("2link-boxes.yaml"));
    ASSERT_EQ(scene.armType(), ArmType::Planar);
    ASSERT_NE(scene.planarArm(), nullptr);
    EXPECT_EQ(scene.planarArm()->lengths(), (std::vector<double>{5.0, 5.0}));
    for (const JointLimits& l : scene.limits()) {
        EXPECT_FALSE(l.continuous);
        EXPECT_NEAR(l.lo, -2.0 * kPi / 3.0, 1e-12);
        EXPECT_NEAR(l.hi, 2.0 * kPi / 3.0, 1e-12);
    }
    EXPECT_EQ(scene.taskGrid().width(), 20);
    EXPECT_EQ(scene.taskGrid().height(), 20);
    EXPECT_DOUBLE_EQ(scene.taskGrid().cellSize(), 1.0);
    const Eigen::Vector2d centre =
        scene.taskGrid().origin() + 0.5 * scene.taskGrid().cellSize() * Eigen::Vector2d(20.0, 20.0);
    EXPECT_LT((centre - scene.planarArm()->base()).norm(), 1e-12);
    ASSERT_EQ(scene.graphType(), SceneGraphType::Sheets);
    ASSERT_NE(scene.sheetGraph(), nullptr);
    EXPECT_EQ(scene.sheetGraph()->sheetCount(), 2);
    EXPECT_GT(scene.sheetGraph()->crossEdgeCount(), 0u);
    // The goal group holds every arm solution of the goal cell: both elbows where both exist.
    EXPECT_EQ(scene.goalVertices(), scene.sheetGraph()->group(scene.goal().cell));
}

GTEST_TEST(BundledScenes, TheBucketLabTouchesOnlyWithItsEndEffector) {
    // ch. 3.4: only the spherical end-effector meets the buckets.
    const Scene scene = Scene::load(bundled("scara-buckets.yaml"));
    ASSERT_EQ(scene.armType(), ArmType::Scara);
    const auto& shapes = scene.world().arm().shapes();
    ASSERT_EQ(shapes.size(), 1u);
    EXPECT_EQ(shapes[0].link, 3u);  // the tool
    // Quill and wrist stay at their start values on every vertex; the tool height is the task plane.
    EXPECT_EQ(scene.activeJoints(), (std::vector<int>{0, 1}));
    std::vector<VertexId> all;
    scene.graph().vertices(all);
    for (VertexId v : all) {
        const Eigen::VectorXd q = scene.configuration(v);
        EXPECT_DOUBLE_EQ(q[2], scene.start()[2]);
        EXPECT_DOUBLE_EQ(q[3], scene.start()[3]);
        EXPECT_NEAR(scene.toolPoint(q).z(), 0.10, 1e-12);
    }
}

GTEST_TEST(BundledScenes, TheWorkCellArmIsASixJointLattice) {
    const Scene scene = Scene::load(bundled("workcell-6dof.yaml"));
    EXPECT_EQ(scene.armType(), ArmType::Serial);
    EXPECT_EQ(scene.dof(), 6);
    ASSERT_EQ(scene.graphType(), SceneGraphType::Lattice);
    ASSERT_NE(scene.lattice(), nullptr);
    EXPECT_EQ(static_cast<std::size_t>(scene.lattice()->dof()), scene.activeJoints().size());
    std::uint64_t product = 1;
    for (int s : scene.lattice()->steps()) product *= static_cast<std::uint64_t>(s);
    EXPECT_EQ(scene.vertexCount(), product);
    // Held joints keep their start values.
    const Eigen::VectorXd q = scene.configuration(scene.vertexCount() - 1);
    for (int j = 0; j < scene.dof(); ++j)
        if (std::find(scene.activeJoints().begin(), scene.activeJoints().end(), j) == scene.activeJoints().end()) {
            EXPECT_DOUBLE_EQ(q[j], scene.start()[j]);
        }
}

GTEST_TEST(SceneProblems, FindGoalHasOneGroupAndCoverGoalOnePerMappedCell) {
    const Scene scene = Scene::load(bundled("3link-boxes.yaml"));
    const Problem find = scene.findGoalProblem();
    EXPECT_EQ(find.kind, ProblemKind::FindGoal);
    EXPECT_EQ(find.start, scene.startVertex());
    EXPECT_EQ(find.goals.groupCount(), 1u);
    EXPECT_EQ(find.goals.activeGoals(), scene.goalVertices());

    const Problem cover = scene.coverGoalProblem();
    EXPECT_EQ(cover.kind, ProblemKind::CoverGoal);
    EXPECT_EQ(cover.goals.groupCount(), scene.mappedCellCount());
    // The start's cell is covered from the outset.
    EXPECT_EQ(cover.goals.activeGroupCount(), scene.mappedCellCount() - 1);
    EXPECT_FALSE(cover.goals.isGoal(scene.startVertex()));
}

GTEST_TEST(SceneProblems, ScaraBaseYawTurnsTheSheetsWithIt) {
    // A SCARA whose base is turned by 90 degrees: theta1 = 0 then points along world +y. The sheet
    // graph works in world angles; configuration() must give the arm's own joint values back.
    const sensorplan::testing::ScratchDir dir("scene-load");
    const fs::path file = dir / "yawed-scara.yaml";
    std::ofstream(file) << R"(
arm:
  type: scara
  base: {xyz: [0.1, -0.2, 0.5], rpy: [0, 0, 1.5707963267948966]}
  links:
    - {length: 0.4, limits: [-1.0, 1.0]}
    - {length: 0.3, limits: [-2.5, 2.5]}
    - {limits: [-0.4, 0]}
    - {continuous: true, geometry: [{type: sphere, radius: 0.03}]}
task_grid: {center: [0.1, -0.2], cells: [16, 16], cell_size: 0.1}
graph: {type: sheets}
start: [0.0, 1.0, -0.4, 0]
goal: {point: [0.05, 0.35]}
)";
    const Scene scene = Scene::load(file.string());
    std::vector<VertexId> all;
    scene.graph().vertices(all);
    ASSERT_FALSE(all.empty());
    for (VertexId v : all) {
        const Eigen::VectorXd q = scene.configuration(v);
        EXPECT_TRUE(scene.limits()[0].contains(q[0])) << q.transpose();
        EXPECT_EQ(scene.taskCell(q), scene.cell(v));
    }
    // With theta1 in [-1, 1] turned to world +y, the elbow (link 2's frame) lies at least
    // 0.4 cos 1 = 0.216 m north of the base.
    for (VertexId v : all)
        EXPECT_GT(scene.chain().linkFrames(scene.configuration(v))[1].translation().y(), -0.2 + 0.216);
}

GTEST_TEST(ArmSensor, AMotionThroughAnObstacleFailsBothWaysAndIsCounted) {
    const Scene scene = Scene::load(bundled("2link-unreachable.yaml"));
    ArmSensor sensor(scene);
    // Find an edge whose end lies in collision: the sensor must refuse it from either side.
    std::vector<VertexId> all, nbrs;
    scene.graph().vertices(all);
    VertexId u = kNoVertex, w = kNoVertex;
    for (VertexId v : all) {
        if (!scene.world().stateValid(scene.configuration(v))) continue;
        scene.graph().neighbors(v, nbrs);
        for (VertexId n : nbrs)
            if (!scene.world().stateValid(scene.configuration(n))) {
                u = v;
                w = n;
                break;
            }
        if (u != kNoVertex) break;
    }
    ASSERT_NE(u, kNoVertex) << "the scene should have vertices next to obstacles";
    EXPECT_FALSE(sensor.tryMove(u, w));
    EXPECT_FALSE(sensor.tryMove(w, u));
    EXPECT_EQ(sensor.motionChecks(), 2u);
    EXPECT_EQ(sensor.failedMotions(), 2u);
    // A free edge out of the start succeeds both ways.
    scene.graph().neighbors(scene.startVertex(), nbrs);
    bool someFree = false;
    for (VertexId n : nbrs) {
        const bool there = sensor.tryMove(scene.startVertex(), n);
        EXPECT_EQ(there, sensor.tryMove(n, scene.startVertex()));
        someFree = someFree || there;
    }
    EXPECT_TRUE(someFree);
    EXPECT_EQ(sensor.motionChecks(), 2u + 2u * nbrs.size());
    EXPECT_EQ(scene.world().counters().motionChecks, sensor.motionChecks());
}

}  // namespace

namespace {

// Scene loading walks a serial chain's lattice link frame by link frame (src/scene/LatticeCells.h)
// instead of running forward kinematics per vertex. Setup: random 5-joint chains (tilted axes of
// any length, origins with rotations, a prismatic joint, a continuous joint, a held joint, the base
// turned), their lattices small enough to visit whole. Expect every vertex's cell to be exactly
// the one the scene's own forward kinematics gives its configuration, and most vertices mapped.
GTEST_TEST(SceneProblems, SerialLatticeCellsAreThoseOfForwardKinematicsVertexByVertex) {
    const sensorplan::testing::ScratchDir dir("scene-load");
    std::mt19937 rng(20261223);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto num = [&](double scale) { return std::to_string(scale * u(rng)); };
    auto vec = [&](double scale) { return "[" + num(scale) + ", " + num(scale) + ", " + num(scale) + "]"; };
    for (int trial = 0; trial < 6; ++trial) {
        SCOPED_TRACE("trial " + std::to_string(trial));
        std::ostringstream yaml;
        yaml << "arm:\n  type: serial\n  base: {xyz: " << vec(0.2) << ", rpy: " << vec(3.0) << "}\n  joints:\n";
        const char* kinds[] = {"limits: [-2.0, 2.5]", "continuous: true", "type: prismatic, limits: [0, 0.3]",
                               "limits: [-1.5, 1.0]", "limits: [-3.0, 3.0]"};
        for (int j = 0; j < 5; ++j) {
            const int kind = (j + trial) % 5;
            yaml << "    - {axis: " << vec(2.0) << ", origin: {xyz: " << vec(0.3) << ", rpy: " << vec(3.0) << "}, "
                 << kinds[kind] << (j == 4 ? ", geometry: [{type: sphere, radius: 0.01}]" : "") << "}\n";
        }
        yaml << "  tool: {xyz: " << vec(0.2) << "}\n"
             << "task_grid: {center: [0, 0], cells: [12, 12], cell_size: 0.2, z: 0, height_tolerance: 3}\n"
             << "graph: {type: lattice, steps: [" << 3 + trial % 3 << ", 4, " << (trial % 2 ? 1 : 5) << ", 3, "
             << 6 - trial % 2 << "]}\n"
             << "start: [0.1, 0.2, 0.1, 0, 0.3]\n";
        const fs::path file = dir / ("chain" + std::to_string(trial) + ".yaml");
        std::ofstream(file) << yaml.str();
        const Scene scene = Scene::load(file.string());
        ASSERT_EQ(scene.graphType(), SceneGraphType::Lattice);
        std::vector<VertexId> all;
        scene.graph().vertices(all);
        ASSERT_EQ(all.size(), scene.vertexCount());
        std::size_t mapped = 0;
        for (VertexId v : all) {
            const std::optional<std::size_t> c = scene.cell(v);
            ASSERT_EQ(c, scene.taskCell(scene.configuration(v))) << "vertex " << v;
            mapped += c.has_value();
        }
        EXPECT_GT(mapped, all.size() / 2) << yaml.str();
    }
}

}  // namespace
