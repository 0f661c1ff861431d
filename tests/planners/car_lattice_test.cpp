// steps_per_joint = 0 on a car's space (Dubins, Reeds-Shepp): the lattice follows the turning
// radius (LatticeSizing.h: kCarSpacing, kCarHeadings; and the extent, car_extent_test.cpp), not a tiny move measured
// with the car's distance (which asked for 4096 x 4096 x 33 values), and its vertices are joined by car motions
// (planners/CarLattice.h). SE2 keeps the rule of every other space. A forward-only car (Dubins) is
// searched by OSP and P-DFS with directed knowledge: their paths are valid in the direction travelled.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "sensorplan/graph/Graph.h"
#include "sensorplan/planners/DFS.h"
#include "sensorplan/planners/LatticeSizing.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// @p space on [0, side]^2, valid where @p free(x, y), from @p start to @p goal (x, y, yaw); a
/// validity-checking resolution of @p resolution when it is above 0.
std::shared_ptr<og::SimpleSetup> carProblem(const std::shared_ptr<ob::SE2StateSpace>& space, double side,
                                            std::function<bool(double, double)> free, std::array<double, 3> start,
                                            std::array<double, 3> goal, double resolution = 0) {
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(side);
    space->setBounds(bounds);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    const ob::SpaceInformation* si = ss->getSpaceInformation().get();
    ss->setStateValidityChecker([si, free = std::move(free)](const ob::State* s) {
        const auto* q = s->as<ob::SE2StateSpace::StateType>();
        return si->satisfiesBounds(s) && free(q->getX(), q->getY());
    });
    if (resolution > 0) ss->getSpaceInformation()->setStateValidityCheckingResolution(resolution);
    ob::ScopedState<ob::SE2StateSpace> from(space), to(space);
    from->setXY(start[0], start[1]);
    from->setYaw(start[2]);
    to->setXY(goal[0], goal[1]);
    to->setYaw(goal[2]);
    ss->setStartAndGoalStates(from, to);
    return ss;
}

/// OMPL's GeometricCarPlanning "easy" problem on @p space: 18 x 18, a wall at 5 <= x <= 13 open
/// for 8.5 < y < 9.5, start (1, 1, 0), goal (17, 17, -0.99 pi).
std::shared_ptr<og::SimpleSetup> carDemo(const std::shared_ptr<ob::SE2StateSpace>& space) {
    return carProblem(
        space, 18, [](double x, double y) { return x < 5 || x > 13 || (y > 8.5 && y < 9.5); }, {1, 1, 0},
        {17, 17, -0.99 * M_PI}, 0.005);
}

std::vector<int> defaultSteps(const std::shared_ptr<og::SimpleSetup>& ss) {
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    p->setProblemDefinition(ss->getProblemDefinition());
    p->setup();
    return p->latticeSteps();
}

TEST(CarLattice, FollowsTheTurningRadius) {
    // Radius 1 on 18 x 18: a step of 1 in x and y (19 values), quarter turns; OSP's lattice of a
    // forward-only car, anchored at the goal's heading, a step of about 1.05 (18 values: 18 / 17).
    EXPECT_EQ(defaultSteps(carDemo(std::make_shared<ob::DubinsStateSpace>(1.0))), (std::vector<int>{18, 18, 4}));
    EXPECT_EQ(defaultSteps(carDemo(std::make_shared<ob::ReedsSheppStateSpace>(1.0))), (std::vector<int>{19, 19, 4}));
    // Radius 2: steps of 2 (10 values, kCarValuesAcross); radius 10: a spacing of 2 too, its quarter
    // turns 5 cells ahead and aside (a spacing of 10 gave the fewest values, 3).
    EXPECT_EQ(defaultSteps(carDemo(std::make_shared<ob::DubinsStateSpace>(2.0))), (std::vector<int>{10, 10, 4}));
    EXPECT_EQ(defaultSteps(carDemo(std::make_shared<ob::ReedsSheppStateSpace>(10.0))),
              (std::vector<int>{kCarValuesAcross, kCarValuesAcross, kCarHeadings}));
}

TEST(CarLattice, Se2KeepsTheResolutionRule) {
    // SE2's distance is locally proportional: the validity resolution sets its steps, finer than a car's.
    const std::vector<int> steps = defaultSteps(carDemo(std::make_shared<ob::SE2StateSpace>()));
    ASSERT_EQ(steps.size(), 3u);
    EXPECT_GT(steps[0], 19);
    EXPECT_GT(steps[2], kCarHeadings);
}

TEST(CarLattice, ReedsSheppDemoSolvedAtDefaultSettings) {
    for (int which = 0; which < 2; ++which) {
        auto ss = carDemo(std::make_shared<ob::ReedsSheppStateSpace>(1.0));
        auto si = ss->getSpaceInformation();
        ob::PlannerPtr p = which == 0 ? ob::PlannerPtr(std::make_shared<OSP>(si)) : std::make_shared<PDFS>(si);
        ss->setPlanner(p);
        ASSERT_EQ(ss->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION) << p->getName();
        const og::PathGeometric& path = ss->getSolutionPath();
        EXPECT_TRUE(path.check()) << p->getName();
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1))) << p->getName() << " segment " << i;
        // The passage is 1 wide: the path goes through it, not around the 18 x 18 box's border.
        EXPECT_LT(path.length(), 80.0) << p->getName();
    }
}

/// Every segment of @p path passes checkMotion() from its first state to its second.
void expectValidForward(const ob::SpaceInformationPtr& si, const og::PathGeometric& path, const std::string& who) {
    EXPECT_TRUE(path.check()) << who;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1))) << who << " segment " << i;
}

/// OSP's or (@p osp false) P-DFS's solution of @p ss, returning @p solution (known_shortest,
/// executed); EXPECTs it exact and valid in the direction travelled. @return its length (0 unsolved).
double solvedForward(const std::shared_ptr<og::SimpleSetup>& ss, bool osp, const char* solution) {
    auto si = ss->getSpaceInformation();
    ob::PlannerPtr p = osp ? ob::PlannerPtr(std::make_shared<OSP>(si)) : std::make_shared<PDFS>(si);
    p->params().setParam("solution", solution);
    ss->setPlanner(p);
    const std::string who = p->getName() + " " + solution;
    const ob::PlannerStatus status = ss->solve(30.0);
    EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << who;
    if (status != ob::PlannerStatus::EXACT_SOLUTION) return 0;
    expectValidForward(si, ss->getSolutionPath(), who);
    return ss->getSolutionPath().length();
}

TEST(CarLattice, DubinsDemoSolvedByOspAndPdfsAtDefaultSettings) {
    for (const bool osp : {true, false}) {
        // Through the passage (RRTConnect's raw paths here: 52-80, bench/se2_defaults). P-DFS's
        // executed walk may go round; what it returns is the shortest route verified through the
        // vertices it drove to (before that: its tree's branch, 205).
        const double known = solvedForward(carDemo(std::make_shared<ob::DubinsStateSpace>(1.0)), osp, "known_shortest");
        EXPECT_GT(known, 0.0);
        EXPECT_LT(known, 80.0) << (osp ? "OSP" : "PDFS");
        EXPECT_GE(solvedForward(carDemo(std::make_shared<ob::DubinsStateSpace>(1.0)), osp, "executed"), known);
    }
}

TEST(CarLattice, DubinsProblemOfAFewBoxesSolvedByOspAndPdfsAtDefaultSettings) {
    // A 10 x 10 room of three boxes (bench/se2_defaults' room-3-boxes); the start faces a box 1
    // ahead, so the one way out is a three-quarter turn. P-DFS drives into dead ends a forward-only
    // car cannot step back from: it backs up over edges verified forward, or from its start.
    auto space = std::make_shared<ob::DubinsStateSpace>(1.0);
    const auto room = [](double x, double y) {
        return !((x >= 2 && x <= 3 && y <= 6) || (x >= 5 && x <= 6 && y >= 4) ||
                 (x >= 7.5 && x <= 9 && y >= 2 && y <= 3));
    };
    for (const bool osp : {true, false}) {
        // RRTConnect's raw paths here: 36-50 (bench/se2_defaults); P-DFS's tree branch was 104.
        const double known =
            solvedForward(carProblem(space, 10, room, {1, 1, 0}, {9, 9, M_PI / 2}), osp, "known_shortest");
        EXPECT_GT(known, 0.0);
        EXPECT_LT(known, 60.0) << (osp ? "OSP" : "PDFS");
        EXPECT_GE(solvedForward(carProblem(space, 10, room, {1, 1, 0}, {9, 9, M_PI / 2}), osp, "executed"), known);
    }
}

TEST(CarLattice, DfsOnADubinsCarWarnsThatItsProofIsUnderTheBothWaysRule) {
    // The room of three boxes OSP and P-DFS solve above, searched by DFS at default settings. DFS
    // steps back along its tree, so it counts an edge open only when the motion is valid both
    // ways, and a forward-only car's reverse motions are loops: its "unreachable" is a proof under
    // that rule, not on the directed lattice. An outside user at OMPL's LOG_WARN saw ABORT and
    // goal_unreachable = 1 with nothing said (the reason was an Info line): it is a warning now.
    struct Captured : ompl::msg::OutputHandler {
        void log(const std::string& text, ompl::msg::LogLevel, const char*, int) override { all += text + "\n"; }
        std::string all;
    } captured;
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::useOutputHandler(&captured);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto space = std::make_shared<ob::DubinsStateSpace>(1.0);
    const auto room = [](double x, double y) {
        return !((x >= 2 && x <= 3 && y <= 6) || (x >= 5 && x <= 6 && y >= 4) ||
                 (x >= 7.5 && x <= 9 && y >= 2 && y <= 3));
    };
    auto ss = carProblem(space, 10, room, {1, 1, 0}, {9, 9, M_PI / 2});
    auto dfs = std::make_shared<DFS>(ss->getSpaceInformation());
    ss->setPlanner(dfs);
    const ob::PlannerStatus status = ss->solve(30.0);
    ompl::msg::restorePreviousOutputHandler();
    ompl::msg::setLogLevel(level);
    ASSERT_EQ(status, SensorBasedPlanner::kUnreachableStatus);
    EXPECT_TRUE(dfs->provedUnreachable());
    EXPECT_NE(captured.all.find("DFS: no path on this graph"), std::string::npos) << captured.all;
    EXPECT_NE(captured.all.find("valid both ways (OSP and PDFS keep the directions apart)"), std::string::npos)
        << captured.all;
}

TEST(CarLattice, NeighboursAreCarMotionsBothWays) {
    // The car's graph: six neighbours inside the bounds (three ahead, three back), and every
    // neighbour lists the vertex back (the topology the knowledge keeps directions on).
    for (const bool dubins : {true, false}) {
        auto ss = dubins ? carDemo(std::make_shared<ob::DubinsStateSpace>(1.0))
                         : carDemo(std::make_shared<ob::ReedsSheppStateSpace>(1.0));
        auto p = std::make_shared<OSP>(ss->getSpaceInformation());
        p->setProblemDefinition(ss->getProblemDefinition());
        p->setup();
        const Graph& g = *p->graph();
        ASSERT_TRUE(g.vertexCount().has_value());
        std::vector<VertexId> all, nbrs, back;
        g.vertices(all);
        std::size_t six = 0;
        for (VertexId v : all) {
            g.neighbors(v, nbrs);
            ASSERT_LE(nbrs.size(), 6u);
            six += nbrs.size() == 6;
            for (VertexId w : nbrs) {
                g.neighbors(w, back);
                EXPECT_NE(std::find(back.begin(), back.end(), v), back.end()) << g.describe(v) << " " << g.describe(w);
            }
        }
        EXPECT_GT(six, all.size() / 2);
    }
}

}  // namespace
}  // namespace sensorplan
