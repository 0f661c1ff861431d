// sensorplan's planners through OMPL on bundled scenes: coverage posed as a CoverageGoal, goals
// on the wrap of continuous joints, and proved-unreachable goals where OMPL's planners time out.
#include <gtest/gtest.h>

#include <chrono>

#include <ompl/util/Console.h>

#include "sensorplan/core/Error.h"
#include "sensorplan/planners/SensorBasedPlanner.h"
#include "sensorplan/scene/SceneOracle.h"
#include "sensorplan/scene/SceneSetup.h"

namespace sensorplan {
namespace {

std::string scenePath(const char* name) {
    return std::string(SENSORPLAN_DATA_DIR) + "/" + name;
}

class ScenePlanner : public ::testing::Test {
  protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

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
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("RRTsideways"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("RRTConnect"), std::string::npos);
    }
}

}  // namespace
}  // namespace sensorplan
