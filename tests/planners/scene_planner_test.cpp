// sensorplan's planners through OMPL on bundled scenes: coverage posed as a CoverageGoal, goals
// on the wrap of continuous joints, and proved-unreachable goals where OMPL's planners time out.
#include <gtest/gtest.h>

#include <chrono>

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/planners/ArmMotionValidator.h"
#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/planners/SceneSetup.h"
#include "sensorplan/planners/SensorBasedPlanner.h"
#include "sensorplan/scene/SceneOracle.h"

namespace sensorplan {
namespace {

std::string scenePath(const char* name) {
    return std::string(SENSORPLAN_DATA_DIR) + "/" + name;
}

class ScenePlanner : public ::testing::Test {
  protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(ScenePlanner, OmplsMotionsAreTheWorldsMotionFree) {
    // Setup: 2link-boxes posed for OMPL; every edge out of the first 40 vertices checked both through
    // the SpaceInformation and by CollisionWorld::motionFree. Expect the ArmMotionValidator installed,
    // the same verdicts, OMPL's counts of valid and invalid motions, and for a blocked edge a lastValid
    // state that is free, at the fraction the world reports.
    const Scene scene = Scene::load(scenePath("2link-boxes.yaml"));
    const OmplScene problem = makeOmplScene(scene);
    const auto si = problem.setup->getSpaceInformation();
    ASSERT_EQ(si->getMotionValidator().get(), problem.motions.get());
    const JointSpaceMapping mapping(si->getStateSpace());
    ompl::base::ScopedState<> a(si), b(si), last(si);
    std::vector<VertexId> vertices, nbrs;
    scene.graph().vertices(vertices);
    std::uint64_t valid = 0, invalid = 0;
    bool blockedSeen = false;
    for (std::size_t i = 0; i < std::min<std::size_t>(40, vertices.size()); ++i) {
        scene.graph().neighbors(vertices[i], nbrs);
        for (VertexId w : nbrs) {
            const Eigen::VectorXd qa = scene.configuration(vertices[i]), qb = scene.configuration(w);
            mapping.fromVector(qa, a.get());
            mapping.fromVector(qb, b.get());
            const bool free = scene.world().motionFree(qa, qb, scene.resolution());
            EXPECT_EQ(si->checkMotion(a.get(), b.get()), free);
            ++(free ? valid : invalid);
            if (free || blockedSeen) continue;
            blockedSeen = true;
            MotionStop stop;
            EXPECT_FALSE(scene.world().motionFree(qa, qb, scene.resolution(), &stop));
            std::pair<ompl::base::State*, double> lastValid(last.get(), -1.0);
            EXPECT_FALSE(problem.motions->checkMotion(a.get(), b.get(), lastValid));
            ++invalid;
            EXPECT_DOUBLE_EQ(lastValid.second, stop.lastFreeFraction);
            EXPECT_TRUE((mapping.toVector(last.get()) - stop.lastFree).cwiseAbs().maxCoeff() < 1e-12);
            if (stop.firstContactStep > 0) {
                EXPECT_TRUE(scene.world().stateValid(mapping.toVector(last.get())));
            }
        }
    }
    EXPECT_TRUE(blockedSeen);
    EXPECT_EQ(problem.motions->getValidMotionCount(), valid);
    EXPECT_EQ(problem.motions->getInvalidMotionCount(), invalid);
}

TEST_F(ScenePlanner, CoverageGoalCoversEveryReachableCell) {
    // Setup: the thesis's 2-link arm among boxes, cover-goal through OMPL. Expect: an exact
    // "solution" (the covering trajectory) whose task cells are exactly the oracle's reachable cells.
    const Scene scene = Scene::load(scenePath("2link-boxes.yaml"));
    const std::uint64_t reachable = reachableCells(scene);
    for (const char* name : {"OSP", "PDFS"}) {
        OmplScene problem = makeOmplScene(scene, ProblemKind::CoverGoal);
        auto planner = makePlanner(name, problem, scene);
        problem.setup->setPlanner(planner);
        ASSERT_EQ(problem.setup->solve(30.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << name;
        const auto& p = dynamic_cast<const SensorBasedPlanner&>(*planner);
        EXPECT_EQ(p.coveredCells(), reachable) << name;
        EXPECT_TRUE(problem.setup->getSolutionPath().check()) << name;
        EXPECT_EQ(problem.setup->getSolutionPath().getStateCount(), p.lastResult().trajectory.size() + 1);
    }
}

TEST_F(ScenePlanner, GoalOnTheWrapOfContinuousJointsIsReached) {
    // horn-3: SO2 joints, goal joint 0 at pi - 0.001, whose lattice vertex sits at -pi.
    const Scene scene = Scene::load(scenePath("horn-3.yaml"));
    for (const char* name : {"OSP", "PDFS", "DFS"}) {
        OmplScene problem = makeOmplScene(scene);
        problem.setup->setPlanner(makePlanner(name, problem, scene));
        EXPECT_EQ(problem.setup->solve(30.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << name;
        EXPECT_TRUE(problem.setup->getSolutionPath().check()) << name;
    }
}

TEST_F(ScenePlanner, EnclosedGoalIsProvedUnreachableFastWhileRrtConnectTimesOut) {
    // The goal states are valid (the goal is cut off by a wall, not inside one), so the sampling
    // planners keep sampling until their time runs out.
    const Scene scene = Scene::load(scenePath("2link-unreachable-wall.yaml"));
    for (const char* name : {"OSP", "PDFS"}) {
        OmplScene problem = makeOmplScene(scene);
        auto planner = makePlanner(name, problem, scene);
        problem.setup->setPlanner(planner);
        EXPECT_EQ(problem.setup->solve(10.0), SensorBasedPlanner::kUnreachableStatus) << name;
        // "Fast" as observed, not timed: the search ended by its proof, not by the time limit.
        const auto& p = dynamic_cast<const SensorBasedPlanner&>(*planner);
        EXPECT_TRUE(p.provedUnreachable()) << name;
        EXPECT_FALSE(p.lastResult().stopped) << name;
        EXPECT_GT(p.lastResult().failedMoves, 0u) << name << ": proved by exploring";
    }
    OmplScene problem = makeOmplScene(scene);
    problem.setup->setPlanner(makePlanner("RRTConnect", problem, scene));
    const auto status = problem.setup->solve(0.5);
    EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
}

TEST_F(ScenePlanner, UnknownPlannerNameIsRefusedNamingIt) {
    const Scene scene = Scene::load(scenePath("2link-boxes.yaml"));
    OmplScene problem = makeOmplScene(scene);
    try {
        makePlanner("RRTsideways", problem, scene);
        FAIL();
    } catch (const ompl::Exception& e) {  // allocatePlanner's: the CLI looks a user's name up first
        EXPECT_NE(std::string(e.what()).find("RRTsideways"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("RRTConnect"), std::string::npos);
    }
}

}  // namespace
}  // namespace sensorplan
