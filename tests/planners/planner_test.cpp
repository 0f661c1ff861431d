// OMPL-style tests of sensorplan::OSP, ::PDFS, ::DFS and ::DStarLite: they plan in SimpleSetup like any OMPL
// planner, honour termination conditions, report invalid starts and prove unreachable goals.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/planners/DFS.h"
#include "sensorplan/planners/DStarLite.h"
#include "sensorplan/planners/Goals.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// A square [-1, 1]^2 with a wall at x = 0 for y < 0.6: the straight line from (-0.8, 0) to
/// (0.8, 0) is blocked, the detour over the top is free. With @p enclose, the goal sits inside a
/// closed box instead, so no path exists.
std::shared_ptr<og::SimpleSetup> planarSetup(bool enclose = false) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-1.0, 1.0);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([enclose](const ob::State* s) {
        const double* q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        if (enclose) {
            const double d = std::max(std::abs(q[0] - 0.6), std::abs(q[1]));
            return d < 0.15 || d > 0.3;  // a square shell around the goal
        }
        return !(std::abs(q[0]) < 0.05 && q[1] < 0.6);
    });
    ss->getSpaceInformation()->setStateValidityCheckingResolution(0.005);
    ob::ScopedState<> start(space), goal(space);
    start[0] = -0.8;
    start[1] = 0.0;
    goal[0] = enclose ? 0.6 : 0.8;
    goal[1] = 0.0;
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

template <class P>
std::shared_ptr<P> planner(const std::shared_ptr<og::SimpleSetup>& ss, int steps = 21) {
    auto p = std::make_shared<P>(ss->getSpaceInformation());
    p->setStepsPerJoint(steps);
    ss->setPlanner(p);
    return p;
}

class PlannerTest : public ::testing::Test {
  protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(PlannerTest, OspSolvesAroundTheWallWithAValidPath) {
    // Setup: wall between start and goal. Expect: exact solution, a valid path from start to goal.
    auto ss = planarSetup();
    auto osp = planner<OSP>(ss);
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    auto& path = ss->getSolutionPath();
    EXPECT_TRUE(path.check());
    EXPECT_TRUE(ss->getProblemDefinition()->getGoal()->isSatisfied(path.getStates().back()));
    EXPECT_GT(osp->lastResult().failedMoves, 0u);  // it must have felt the wall
    EXPECT_EQ(osp->stopReason(), StopReason::Solved);
    // Each motion is checked once, when first tried; known-open edges are traversed unchecked.
    EXPECT_GE(osp->motionChecks(), osp->lastResult().failedMoves + osp->lastResult().covered - 1);
    EXPECT_LE(osp->motionChecks(), osp->lastResult().moves + osp->lastResult().failedMoves);
}

/// A planner whose clear() keeps what was learnt (a broken clear()), to show that the test below
/// would see one.
template <class P>
class KeepsKnowledgeOnClear : public P {
  public:
    using P::P;
    void clear() override { P::clearQuery(); }
};

/// What one run did: the moves, the motions it had to check, the path's length in states.
struct RunTrace {
    std::vector<VertexId> trajectory;
    std::uint64_t motionChecks = 0;
    std::size_t pathStates = 0;
    bool operator==(const RunTrace& o) const {
        return trajectory == o.trajectory && motionChecks == o.motionChecks && pathStates == o.pathStates;
    }
    bool operator!=(const RunTrace& o) const { return !(*this == o); }
};

/// Solves planarSetup() with @p p (which must be set on @p ss) and records the run.
RunTrace solveAndTrace(og::SimpleSetup& ss, const SensorBasedPlanner& p) {
    RunTrace t;
    EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION) << p.getName();
    EXPECT_TRUE(ss.getSolutionPath().check()) << p.getName();
    t.trajectory = p.lastResult().trajectory;
    t.motionChecks = p.motionChecks();
    t.pathStates = ss.getSolutionPath().getStateCount();
    return t;
}

/// Solve, SimpleSetup::clear() (which calls the planner's clear()), solve: the second solve must
/// be the run of a fresh planner, move for move and motion check for motion check. Planners keep
/// their knowledge between solves unless cleared, and a run that starts knowing edges is another
/// run (OSP checks fewer motions, P-DFS and DFS take other branches), so a clear() that forgot
/// nothing would show; the control runs below show that it would.
template <class P>
void expectClearStartsAfresh() {
    const auto fresh = [] {
        auto ss = planarSetup();
        auto p = planner<P>(ss);
        return solveAndTrace(*ss, *p);
    }();
    ASSERT_GT(fresh.motionChecks, 0u);

    auto ss = planarSetup();
    auto p = planner<P>(ss);
    EXPECT_EQ(solveAndTrace(*ss, *p), fresh) << p->getName() << ": the first solve is not deterministic";
    ss->clear();
    EXPECT_EQ(p->knownEdges(), 0u) << p->getName();
    const RunTrace again = solveAndTrace(*ss, *p);
    EXPECT_EQ(again.trajectory, fresh.trajectory) << p->getName();
    EXPECT_EQ(again.motionChecks, fresh.motionChecks) << p->getName();
    EXPECT_EQ(again.pathStates, fresh.pathStates) << p->getName();

    // Controls: solving again without clear() reuses what was learnt, and so does a planner whose
    // clear() keeps it: both runs differ from a fresh planner's.
    ss->getProblemDefinition()->clearSolutionPaths();
    EXPECT_NE(solveAndTrace(*ss, *p), fresh) << p->getName() << " without clear()";
    auto broken = planarSetup();
    auto b = std::make_shared<KeepsKnowledgeOnClear<P>>(broken->getSpaceInformation());
    b->setStepsPerJoint(21);
    broken->setPlanner(b);
    EXPECT_EQ(solveAndTrace(*broken, *b), fresh);
    broken->clear();
    EXPECT_NE(solveAndTrace(*broken, *b), fresh) << p->getName() << " with a broken clear()";
}

TEST_F(PlannerTest, EveryAlgorithmSolvesClearsAndSolvesAgainDeterministically) {
    ASSERT_NO_FATAL_FAILURE(expectClearStartsAfresh<OSP>());
    ASSERT_NO_FATAL_FAILURE(expectClearStartsAfresh<PDFS>());
    ASSERT_NO_FATAL_FAILURE(expectClearStartsAfresh<DFS>());
    ASSERT_NO_FATAL_FAILURE(expectClearStartsAfresh<DStarLite>());
}

// D* Lite keeps g and rhs values, not marks: the `marking` parameter is accepted (any planner of the
// registry takes it) and changes nothing, move for move and motion check for motion check.
TEST_F(PlannerTest, DStarLiteIgnoresTheMarkingParameter) {
    std::vector<RunTrace> traces;
    for (const char* marking : {"incremental", "scratch"}) {
        auto ss = planarSetup();
        auto p = planner<DStarLite>(ss);
        ASSERT_TRUE(p->params().setParam("marking", marking));
        traces.push_back(solveAndTrace(*ss, *p));
        EXPECT_GT(p->lastResult().failedMoves, 0u);  // it felt the wall
        EXPECT_GT(p->lastResult().expansions, 0u);
        EXPECT_GT(p->lastResult().marks, 0u);
    }
    EXPECT_EQ(traces[0], traces[1]);
}

TEST_F(PlannerTest, FocusedMarkingMakesTheIncrementalMoves) {
    // Exact marks either way: the same trajectory, motion checks and path; and an enclosed goal is
    // still proved unreachable.
    auto run = [](auto tag, const std::string& marking, bool enclose) {
        using P = typename decltype(tag)::type;
        auto ss = planarSetup(enclose);
        auto p = planner<P>(ss);
        EXPECT_TRUE(p->params().setParam("marking", marking));
        EXPECT_EQ(p->getMarking(), marking);
        if (enclose) {
            EXPECT_EQ(ss->solve(30.0), SensorBasedPlanner::kUnreachableStatus) << p->getName() << " " << marking;
            EXPECT_TRUE(p->lastResult().unreachable);
            return RunTrace{};
        }
        return solveAndTrace(*ss, *p);
    };
    auto both = [&](auto tag) {
        const RunTrace inc = run(tag, "incremental", false), foc = run(tag, "focused", false);
        EXPECT_FALSE(foc.trajectory.empty());
        EXPECT_EQ(foc, inc);
        run(tag, "focused", true);
    };
    both(std::common_type<OSP>{});
    both(std::common_type<PDFS>{});
    both(std::common_type<DFS>{});
}

TEST_F(PlannerTest, RandomPreferenceIsDeterministicPerSeed) {
    auto run = [](unsigned seed) {
        auto ss = planarSetup();
        auto p = planner<PDFS>(ss);
        p->setPreference("random");
        p->setSeed(seed);
        EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
        return p->lastResult().trajectory;
    };
    EXPECT_EQ(run(7), run(7));
    EXPECT_NE(run(7), run(8));
}

TEST_F(PlannerTest, AlwaysTrueTerminationReturnsPromptly) {
    // Observable, not timed (a wall-clock bound flakes under sanitizers and load): the planner
    // says it was stopped and did not search at all.
    auto ss = planarSetup();
    auto p = planner<OSP>(ss);
    ss->setup();
    const auto status = p->solve(ob::plannerAlwaysTerminatingCondition());
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
    EXPECT_TRUE(p->lastResult().stopped);
    EXPECT_EQ(p->lastResult().moves, 0u);
    EXPECT_EQ(p->lastResult().failedMoves, 0u);
    EXPECT_EQ(p->motionChecks(), 0u);
    EXPECT_FALSE(p->provedUnreachable());
    EXPECT_EQ(p->stopReason(), StopReason::Timeout);
}

TEST_F(PlannerTest, NeverValidCheckerGivesInvalidStart) {
    auto ss = planarSetup();
    ss->setStateValidityChecker([](const ob::State*) { return false; });
    auto p = planner<PDFS>(ss);
    EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::INVALID_START);
    EXPECT_EQ(p->stopReason(), StopReason::InvalidStart);
}

TEST_F(PlannerTest, EnclosedGoalIsProvedUnreachableNotTimedOut) {
    // Setup: the goal inside a closed shell. Expect: the search ends on its own with the
    // documented status, well within the time limit, and says so in the planner data.
    for (int which = 0; which < 3; ++which) {
        auto ss = planarSetup(true);
        std::shared_ptr<SensorBasedPlanner> p = which == 0   ? std::shared_ptr<SensorBasedPlanner>(planner<OSP>(ss))
                                                : which == 1 ? std::shared_ptr<SensorBasedPlanner>(planner<PDFS>(ss))
                                                             : planner<DStarLite>(ss);
        const auto status = ss->solve(30.0);
        EXPECT_EQ(status, SensorBasedPlanner::kUnreachableStatus) << p->getName();
        EXPECT_TRUE(p->provedUnreachable());
        EXPECT_FALSE(p->lastResult().stopped) << "ended by the proof, not by the time limit";
        EXPECT_TRUE(p->lastResult().unreachable);
        ob::PlannerData data(ss->getSpaceInformation());
        p->getPlannerData(data);
        EXPECT_EQ(data.properties["goal_unreachable BOOLEAN"], "1");
        EXPECT_EQ(p->stopReason(), StopReason::ProvedUnreachable);
        EXPECT_EQ(data.properties["stop_reason ENUM"], "2");
        EXPECT_GT(data.numEdges(), 0u);
    }
}

TEST_F(PlannerTest, TinyBudgetOnAHugeLatticeStopsNearItsLimit) {
    // Setup: 6 joints x 64 steps (2^36 vertices) and an enclosed goal, so the search could run for
    // ever. Expect: TIMEOUT, the search reports it was stopped, and it returns (a very loose bound
    // of 100 times the 0.2 s limit, for sanitizers and loaded machines; unstopped, it would run
    // for hours).
    auto space = std::make_shared<ob::RealVectorStateSpace>(6);
    space->setBounds(-1.0, 1.0);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([](const ob::State* s) {
        const double* q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        double d = 0;
        for (int i = 0; i < 6; ++i) d = std::max(d, std::abs(q[i] - 0.5));
        return d < 0.1 || d > 0.2;
    });
    ob::ScopedState<> start(space), goal(space);
    for (int i = 0; i < 6; ++i) {
        start[i] = -0.5;
        goal[i] = 0.5;
    }
    ss->setStartAndGoalStates(start, goal);
    auto p = planner<PDFS>(ss, 64);
    ss->setup();
    const auto t0 = std::chrono::steady_clock::now();
    const auto status = p->solve(0.2);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
    EXPECT_LT(dt, 20.0);
    EXPECT_TRUE(p->lastResult().stopped);
    EXPECT_FALSE(p->lastResult().unreachable);
    EXPECT_GT(p->lastResult().marks, 0u);
}

TEST_F(PlannerTest, So2CompoundSpaceAndGoalStatesGroup) {
    // A compound of two SO2 joints; two goal states (two "arm solutions"): reaching either solves.
    auto space = std::make_shared<ob::CompoundStateSpace>();
    space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([](const ob::State*) { return true; });
    auto si = ss->getSpaceInformation();
    ob::ScopedState<> start(space), g1(space), g2(space);
    start[0] = 0.0;
    start[1] = 0.0;
    g1[0] = 3.0;  // far, through the wrap
    g1[1] = 3.0;
    g2[0] = 1.0;
    g2[1] = -1.0;
    auto goals = std::make_shared<ob::GoalStates>(si);
    goals->addState(g1);
    goals->addState(g2);
    ss->setStartState(start);
    ss->setGoal(goals);
    auto p = planner<OSP>(ss, 32);
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss->getSolutionPath().check());
    EXPECT_LT(si->distance(ss->getSolutionPath().getStates().back(), g2.get()), 1e-9);
}

TEST_F(PlannerTest, UnsupportedSpaceIsRefusedWithAClearException) {
    auto space = std::make_shared<ob::SO3StateSpace>();
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([](const ob::State*) { return true; });
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    try {
        p->setup();
        FAIL() << "SO3 accepted";
    } catch (const ompl::Exception& e) {
        EXPECT_NE(std::string(e.what()).find("SO3"), std::string::npos) << e.what();
    }
}

TEST_F(PlannerTest, ParametersAreDeclaredAndValidated) {
    auto ss = planarSetup();
    auto p = planner<OSP>(ss);
    EXPECT_TRUE(p->params().setParam("steps_per_joint", "33"));
    EXPECT_EQ(p->getStepsPerJoint(), 33);
    EXPECT_TRUE(p->params().setParam("marking", "focused"));
    EXPECT_EQ(p->getMarking(), "focused");
    EXPECT_TRUE(p->params().setParam("marking", "scratch"));
    EXPECT_EQ(p->getMarking(), "scratch");
    EXPECT_FALSE(p->params().setParam("marking", "sideways"));  // OMPL's way: false, not an exception
    EXPECT_EQ(p->getMarking(), "scratch");
    EXPECT_THROW(p->setStepsPerJoint(1), ompl::Exception);
    // (What the specs advertise, provingSolutionNonExistence, is tested by what the planner does:
    // EnclosedGoalIsProvedUnreachableNotTimedOut.)
}

TEST_F(PlannerTest, PlannerDataExportsTheExploredGraphAndProperties) {
    auto ss = planarSetup();
    auto p = planner<PDFS>(ss);
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(ss->getSpaceInformation());
    p->getPlannerData(data);
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
    EXPECT_EQ(std::stoull(data.properties["moves INTEGER"]), p->lastResult().moves);
    EXPECT_EQ(std::stoull(data.properties["failed_moves INTEGER"]), p->lastResult().failedMoves);
    // Only edges known open are exported (cost 1); the failed attempts are counted in a property
    // and in the tags of the vertices they were made from (tag = 1 + failed attempts).
    std::size_t openEdges = 0, tagged = 0;
    for (unsigned i = 0; i < data.numVertices(); ++i) {
        std::vector<unsigned> out;
        data.getEdges(i, out);
        for (unsigned j : out) {
            ob::Cost c;
            data.getEdgeWeight(i, j, &c);
            EXPECT_EQ(c.value(), 1.0);
            ++openEdges;
        }
        if (data.getVertex(i).getTag() > 1) tagged += static_cast<std::size_t>(data.getVertex(i).getTag() - 1);
    }
    EXPECT_GT(openEdges, 0u);
    EXPECT_EQ(tagged, p->lastResult().failedMoves);
    EXPECT_EQ(std::stoull(data.properties["failed_attempts INTEGER"]), p->lastResult().failedMoves);
    const auto& progress = p->getPlannerProgressProperties();
    EXPECT_EQ(progress.at("moves INTEGER")(), std::to_string(p->lastResult().moves));
}

}  // namespace
}  // namespace sensorplan
