// The bundled URDF arms (environments/urdf): their forward kinematics against the manufacturers'
// published figures, so that "UR5-class" and "Panda-class" mean the real arms' geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "common/ParallelCases.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/scene/Scene.h"

namespace {

using namespace sensorplan;

Scene armScene(const std::string& urdf, const std::string& base, const std::string& tip, int dof) {
    std::string start = "[";
    for (int i = 0; i < dof; ++i) start += (i ? ", " : "") + std::string(i == 3 && dof == 7 ? "-1.5" : "0");
    start += "]";
    const std::string yaml = "arm: {type: urdf, urdf: " + std::string(SENSORPLAN_DATA_DIR) + "/arms/urdf/" + urdf +
                             ", base_link: " + base + ", tip_link: " + tip +
                             "}\n"
                             "task_grid: {center: [0, 0], cells: [40, 40], cell_size: 0.05}\n"
                             "graph: {type: lattice, steps: 2}\n"
                             "start: " +
                             start + "\n";
    return Scene::fromYaml(yaml, "arm.yaml");
}

// Setup: the UR5 at all joints zero. Expect tool0 where Universal Robots' DH parameters put it,
// x = a2 + a3 = -0.81725, y = -(d4 + d6) = -0.19145, z = d1 - d5 = -0.005491 in the DH base frame,
// which is ROS's base_link turned half a turn about z (ur_description's "base" frame): so x and y
// change sign here.
GTEST_TEST(BundledArms, Ur5AtZeroPutsItsFlangeWhereTheDhParametersSay) {
    const Scene s = armScene("ur5.urdf", "base_link", "tool0", 6);
    ASSERT_EQ(s.dof(), 6);
    const Eigen::Vector3d tool = s.toolPoint(Eigen::VectorXd::Zero(6));
    EXPECT_NEAR(tool.x(), 0.81725, 1e-9) << tool.transpose();
    EXPECT_NEAR(tool.y(), 0.19145, 1e-9) << tool.transpose();
    EXPECT_NEAR(tool.z(), 0.089159 - 0.09465, 1e-9) << tool.transpose();
}

// Setup: the Panda's flange (panda_link8) at all joints zero. Expect Franka's figures from its
// modified DH table: x = a4 + a5 + a7 = 0.0825 - 0.0825 + 0.088, z = d1 + d3 + d5 - d_flange =
// 0.333 + 0.316 + 0.384 - 0.107 (the flange points down at zero).
GTEST_TEST(BundledArms, PandaFlangeMatchesFrankasDhParameters) {
    const Scene s = armScene("panda.urdf", "panda_link0", "panda_link8", 7);
    ASSERT_EQ(s.dof(), 7);
    const Eigen::Vector3d zero = s.chain().endEffector(Eigen::VectorXd::Zero(7)).translation();
    EXPECT_NEAR(zero.x(), 0.088, 1e-9) << zero.transpose();
    EXPECT_NEAR(zero.y(), 0.0, 1e-9) << zero.transpose();
    EXPECT_NEAR(zero.z(), 0.333 + 0.316 + 0.384 - 0.107, 1e-9) << zero.transpose();
}

// Setup: the four real-arm scenes of environments/arms (panda-fine-shelf's 16^7 lattice with its task
// cells computed on first ask, tests/scene/lazy_cells_test.cpp). Expect each to load with every joint on
// the lattice, at least a million vertices, a free start and goal, and no mesh warning; their runs
// (seconds to a minute) are measured in docs/BENCHMARKS.md, not here.
GTEST_TEST(BundledArms, TheRealArmScenesMoveEveryJointOnAMillionVerticesOrMore) {
    const std::string dir = std::string(SENSORPLAN_DATA_DIR) + "/arms/";
    const std::vector<std::tuple<const char*, int, std::uint64_t>> scenes = {
        {"ur5-table-bins.yaml", 6, 1105920},
        {"panda-shelf.yaml", 7, 2097152},
        {"panda-fine-shelf.yaml", 7, 268435456},
        {"ur5-pillar-unreachable.yaml", 6, 1105920}};
    sensorplan::testing::forEachCase(scenes.size(), [&](std::size_t k) {
        const auto& [file, dof, vertices] = scenes[k];
        SCOPED_TRACE(file);
        const Scene s = Scene::load(dir + file);
        EXPECT_EQ(s.dof(), dof);
        EXPECT_EQ(s.activeJoints().size(), static_cast<std::size_t>(dof));
        EXPECT_EQ(s.vertexCount(), vertices);
        EXPECT_GE(s.vertexCount(), 1000000u);
        EXPECT_TRUE(s.world().stateValid(s.start()));
        EXPECT_TRUE(s.world().stateValid(s.configuration(s.startVertex())));
        ASSERT_TRUE(s.hasGoal());
        bool anyFreeGoal = false;
        for (const Eigen::VectorXd& g : s.goalConfigurations()) anyFreeGoal = anyFreeGoal || s.world().stateValid(g);
        EXPECT_TRUE(anyFreeGoal);
        EXPECT_TRUE(s.warnings().empty()) << s.warnings().front();
    });
}

}  // namespace
