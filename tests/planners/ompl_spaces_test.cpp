// sensorplan's planners where OMPL's planners run: every accepted kind of space (RealVector,
// SO2, compounds, SE2, Dubins, Reeds-Shepp), the path a user wants, knowledge kept between
// queries, PlannerData that OMPL's own flow can trust, start states that connect, and parameters
// that fail the OMPL way.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <thread>
#include <utility>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalLazySamples.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/planners/DFS.h"
#include "sensorplan/planners/DStarLite.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

enum class SpaceKind { RealVector, So2Chain, Compound, Se2, Dubins, DubinsValidator, ReedsShepp };

const char* name(SpaceKind k) {
    switch (k) {
        case SpaceKind::RealVector:
            return "RealVector";
        case SpaceKind::So2Chain:
            return "So2Chain";
        case SpaceKind::Compound:
            return "Compound";
        case SpaceKind::Se2:
            return "SE2";
        case SpaceKind::Dubins:
            return "Dubins";
        case SpaceKind::DubinsValidator:
            return "DubinsMotionValidator";
        case SpaceKind::ReedsShepp:
            return "ReedsShepp";
    }
    return "?";
}

/// A wall across the middle of the plane [0, 10]^2 (x in [4.5, 5.5], y < 6.5): the straight way is
/// blocked, the way over the top is free.
bool planeFree(double x, double y) {
    return !(x > 4.5 && x < 5.5 && y < 6.5);
}

/// A feasible query in a space of the given kind, with an obstacle between start and goal.
std::shared_ptr<og::SimpleSetup> makeSetup(SpaceKind kind) {
    ob::StateSpacePtr space;
    std::function<bool(const ob::State*)> valid;
    std::vector<double> start, goal;
    switch (kind) {
        case SpaceKind::RealVector: {
            auto rv = std::make_shared<ob::RealVectorStateSpace>(2);
            rv->setBounds(0.0, 10.0);
            space = rv;
            valid = [](const ob::State* s) {
                const double* q = s->as<ob::RealVectorStateSpace::StateType>()->values;
                return planeFree(q[0], q[1]);
            };
            start = {1, 1};
            goal = {9, 1};
            break;
        }
        case SpaceKind::So2Chain:
        case SpaceKind::Compound: {
            auto c = std::make_shared<ob::CompoundStateSpace>();
            if (kind == SpaceKind::So2Chain) {
                for (int i = 0; i < 3; ++i) c->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
            } else {
                auto rv = std::make_shared<ob::RealVectorStateSpace>(1);
                rv->setBounds(-1.0, 1.0);
                c->addSubspace(rv, 1.0);
                c->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
            }
            space = c;
            // A band of the first two joints blocked, except through a window.
            valid = [c](const ob::State* s) {
                const auto* cs = s->as<ob::CompoundState>();
                // By the subspace's type only: as<>() is a static downcast, never null, and a
                // downcast to the wrong type is undefined behaviour (UBSan: "downcast of address").
                const double a = c->getSubspace(0)->getType() == ob::STATE_SPACE_REAL_VECTOR
                                     ? cs->as<ob::RealVectorStateSpace::StateType>(0)->values[0]
                                     : cs->as<ob::SO2StateSpace::StateType>(0)->value;
                const double b = cs->as<ob::SO2StateSpace::StateType>(1)->value;
                return !(std::abs(b) < 0.4 && a > -0.6);  // a wall in b around 0, open for a <= -0.6
            };
            if (kind == SpaceKind::So2Chain) {
                start = {0.5, -1.0, 0.0};
                goal = {0.5, 1.0, 2.0};
            } else {
                start = {0.5, -1.0};
                goal = {0.5, 1.0};
            }
            break;
        }
        case SpaceKind::Se2:
        case SpaceKind::Dubins:
        case SpaceKind::DubinsValidator:
        case SpaceKind::ReedsShepp: {
            std::shared_ptr<ob::SE2StateSpace> se2;
            if (kind == SpaceKind::Se2) se2 = std::make_shared<ob::SE2StateSpace>();
            if (kind == SpaceKind::Dubins || kind == SpaceKind::DubinsValidator)
                se2 = std::make_shared<ob::DubinsStateSpace>(0.5);
            if (kind == SpaceKind::ReedsShepp) se2 = std::make_shared<ob::ReedsSheppStateSpace>(0.5);
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0.0);
            bounds.setHigh(10.0);
            se2->setBounds(bounds);
            space = se2;
            valid = [](const ob::State* s) {
                const auto* q = s->as<ob::SE2StateSpace::StateType>();
                return planeFree(q->getX(), q->getY());
            };
            start = {1, 1, 0};
            goal = {9, 1, 0};
            break;
        }
    }
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([valid, space](const ob::State* s) { return space->satisfiesBounds(s) && valid(s); });
    auto si = ss->getSpaceInformation();
    if (kind == SpaceKind::DubinsValidator) si->setMotionValidator(std::make_shared<ob::DubinsMotionValidator>(si));
    si->setStateValidityCheckingResolution(0.002);
    ob::ScopedState<> s(space), g(space);
    s = start;
    g = goal;
    ss->setStartAndGoalStates(s, g);
    return ss;
}

std::shared_ptr<SensorBasedPlanner> makePlanner(int which, const ob::SpaceInformationPtr& si) {
    if (which == 0) return std::make_shared<OSP>(si);
    if (which == 1) return std::make_shared<PDFS>(si);
    if (which == 3) return std::make_shared<DStarLite>(si);
    return std::make_shared<DFS>(si);
}

/// Every motion of @p path is valid in the direction travelled.
void expectEverySegmentValid(const ob::SpaceInformationPtr& si, const og::PathGeometric& path,
                             const std::string& what) {
    EXPECT_TRUE(path.check()) << what;
    const std::size_t n = path.getStateCount();
    std::size_t bad = 0;
    for (std::size_t i = 0; i + 1 < n; ++i) bad += !si->checkMotion(path.getState(i), path.getState(i + 1));
    EXPECT_EQ(bad, 0u) << what << ": invalid segments out of " << n - 1;
}

/// Dijkstra over the PlannerData's own edge weights (after computeEdgeWeights()), from its first
/// start vertex to its first goal vertex: the vertex indices, or empty.
std::vector<unsigned> plannerDataShortestPath(const ob::PlannerData& data) {
    if (data.numStartVertices() == 0 || data.numGoalVertices() == 0) return {};
    const unsigned s = data.getStartIndex(0), g = data.getGoalIndex(0);
    std::vector<double> dist(data.numVertices(), std::numeric_limits<double>::infinity());
    std::vector<unsigned> parent(data.numVertices(), ob::PlannerData::INVALID_INDEX);
    using Item = std::pair<double, unsigned>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    dist[s] = 0;
    queue.push({0, s});
    std::vector<unsigned> out;
    while (!queue.empty()) {
        const auto [d, u] = queue.top();
        queue.pop();
        if (d > dist[u]) continue;
        data.getEdges(u, out);
        for (unsigned v : out) {
            ob::Cost c;
            data.getEdgeWeight(u, v, &c);
            if (dist[u] + c.value() < dist[v]) {
                dist[v] = dist[u] + c.value();
                parent[v] = u;
                queue.push({dist[v], v});
            }
        }
    }
    if (!std::isfinite(dist[g])) return {};
    std::vector<unsigned> path{g};
    while (path.back() != s) path.push_back(parent[path.back()]);
    return {path.rbegin(), path.rend()};
}

class SpacesTest : public ::testing::TestWithParam<std::tuple<SpaceKind, int>> {
  protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_P(SpacesTest, SolvesWithValidPathsAndTrustworthyPlannerData) {
    const auto [kind, which] = GetParam();
    auto ss = makeSetup(kind);
    auto si = ss->getSpaceInformation();
    auto p = makePlanner(which, si);
    p->setStepsPerJoint(16);
    ss->setPlanner(p);
    const std::string what = std::string(name(kind)) + "/" + p->getName();
    ASSERT_EQ(ss->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION) << what;

    // The solution (the known shortest path) and the executed trajectory: both valid in the
    // direction travelled, from the exact start to a state satisfying the goal.
    const og::PathGeometric& path = ss->getSolutionPath();
    expectEverySegmentValid(si, path, what + " solution");
    ASSERT_TRUE(p->executedPath());
    expectEverySegmentValid(si, *p->executedPath(), what + " executed");
    EXPECT_TRUE(si->equalStates(path.getState(0), ss->getProblemDefinition()->getStartState(0))) << what;
    EXPECT_TRUE(ss->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1))) << what;
    EXPECT_LE(path.length(), p->executedPath()->length() + 1e-9) << what;

    // PlannerData: valid vertices, valid edges in their direction, and OMPL's flow
    // (computeEdgeWeights, then a shortest path) gives a valid path.
    ob::PlannerData data(si);
    p->getPlannerData(data);
    ASSERT_GT(data.numEdges(), 0u) << what;
    std::size_t badVertices = 0, badEdges = 0;
    std::vector<unsigned> out;
    for (unsigned i = 0; i < data.numVertices(); ++i) {
        badVertices += !si->isValid(data.getVertex(i).getState());
        data.getEdges(i, out);
        for (unsigned j : out) badEdges += !si->checkMotion(data.getVertex(i).getState(), data.getVertex(j).getState());
    }
    EXPECT_EQ(badVertices, 0u) << what;
    EXPECT_EQ(badEdges, 0u) << what;
    EXPECT_GT(std::stoull(data.properties.at("failed_attempts INTEGER")), 0u) << what << ": it must have felt the wall";
    data.computeEdgeWeights();
    const std::vector<unsigned> route = plannerDataShortestPath(data);
    ASSERT_GE(route.size(), 2u) << what;
    og::PathGeometric routePath(si);
    for (unsigned i : route) routePath.append(data.getVertex(i).getState());
    expectEverySegmentValid(si, routePath, what + " PlannerData route");
    EXPECT_TRUE(ss->getGoal()->isSatisfied(routePath.getState(routePath.getStateCount() - 1))) << what;
}

INSTANTIATE_TEST_SUITE_P(AllSpaces, SpacesTest,
                         ::testing::Combine(::testing::Values(SpaceKind::RealVector, SpaceKind::So2Chain,
                                                              SpaceKind::Compound, SpaceKind::Se2, SpaceKind::Dubins,
                                                              SpaceKind::DubinsValidator, SpaceKind::ReedsShepp),
                                            ::testing::Values(0, 1, 2, 3)),
                         [](const auto& param_info) {
                             return std::string(name(std::get<0>(param_info.param))) +
                                    (std::get<1>(param_info.param) == 0   ? "_OSP"
                                     : std::get<1>(param_info.param) == 1 ? "_PDFS"
                                     : std::get<1>(param_info.param) == 2 ? "_DFS"
                                                                          : "_DStarLite");
                         });

class OmplConventionsTest : public ::testing::Test {
  protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
};

TEST_F(OmplConventionsTest, DubinsEdgesAreCheckedBothWaysByDfsAndAsTravelledByOspAndPdfs) {
    // Dubins interpolation is not symmetric. DFS, whose knowledge is undirected (it steps back
    // along its tree), checks a sensed edge both ways: more motion checks than attempts. OSP and
    // P-DFS keep each direction apart (directed knowledge) and check the one they travel.
    auto ss = makeSetup(SpaceKind::Dubins);
    auto p = std::make_shared<DFS>(ss->getSpaceInformation());
    p->setStepsPerJoint(16);
    ss->setPlanner(p);
    ASSERT_EQ(ss->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(p->motionChecks(), p->lastResult().attemptCount());
    for (const bool osp : {true, false}) {
        auto forward = makeSetup(SpaceKind::Dubins);
        std::shared_ptr<SensorBasedPlanner> o;
        if (osp)
            o = std::make_shared<OSP>(forward->getSpaceInformation());
        else
            o = std::make_shared<PDFS>(forward->getSpaceInformation());
        o->setStepsPerJoint(16);
        forward->setPlanner(o);
        ASSERT_EQ(forward->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION) << o->getName();
        EXPECT_LE(o->motionChecks(), o->lastResult().attemptCount()) << o->getName();
    }
    auto rv = makeSetup(SpaceKind::Se2);  // SE2 is symmetric: one check per sensed edge
    auto q = std::make_shared<OSP>(rv->getSpaceInformation());
    q->setStepsPerJoint(16);
    rv->setPlanner(q);
    ASSERT_EQ(rv->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_LE(q->motionChecks(), q->lastResult().attemptCount());
}

/// The start inside a corridor one lattice row wide and open on the left, the goal to its right:
/// the agents try the right end first, then walk back out through the vertices they came by.
std::shared_ptr<og::SimpleSetup> boxSetup() {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 10.0);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([](const ob::State* st) {
        const double x = st->as<ob::RealVectorStateSpace::StateType>()->values[0];
        const double y = st->as<ob::RealVectorStateSpace::StateType>()->values[1];
        const bool right = x > 7.4 && x < 8.0 && y > 4.0 && y < 6.0;
        const bool side = x > 3.0 && x < 8.0 && ((y > 4.0 && y < 4.6) || (y > 5.4 && y < 6.0));
        return !right && !side;
    });
    ss->getSpaceInformation()->setStateValidityCheckingResolution(0.002);
    ob::ScopedState<> start(space), goal(space);
    start = std::vector<double>{5.0, 5.0};
    goal = std::vector<double>{9.0, 5.0};
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

TEST_F(OmplConventionsTest, DefaultSolutionIsTheKnownShortestPathAndTheExecutedOneIsAvailable) {
    auto ss = boxSetup();
    auto si = ss->getSpaceInformation();
    auto p = std::make_shared<PDFS>(si);
    p->setStepsPerJoint(33);
    ss->setPlanner(p);
    EXPECT_EQ(p->getSolution(), "known_shortest");
    ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    const double shortest = ss->getSolutionPath().length();
    const double executed = p->executedPath()->length();
    EXPECT_LT(shortest, executed);  // P-DFS's trace has back-steps
    ob::PlannerData data(si);
    p->getPlannerData(data);
    EXPECT_NEAR(std::stod(data.properties.at("executed_length REAL")), executed, 1e-3);
    // The executed trajectory's vertices are exactly the agent's trajectory.
    EXPECT_EQ(p->executedPath()->getStateCount(), p->lastResult().trajectory.size() + 1);  // + the goal state

    ASSERT_TRUE(p->params().setParam("solution", "executed"));
    ss->getProblemDefinition()->clearSolutionPaths();
    p->clear();
    ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(ss->getSolutionPath().length(), executed, 1e-9);
    expectEverySegmentValid(si, ss->getSolutionPath(), "executed solution");
}

TEST_F(OmplConventionsTest, KnowledgeIsKeptBetweenQueriesAndClearForgetsIt) {
    // Query 1: start -> goal behind the wall. Query 2: the same start to another goal behind it.
    auto query2 = [](og::SimpleSetup& ss) {
        ob::ScopedState<> g(ss.getStateSpace());
        g = std::vector<double>{9.0, 3.0};
        ss.setGoalState(g);
        ss.getProblemDefinition()->clearSolutionPaths();
    };
    auto ss = makeSetup(SpaceKind::RealVector);
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    ss->setPlanner(p);
    ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    const std::uint64_t firstChecks = p->motionChecks();
    const std::uint64_t known = p->knownEdges();
    EXPECT_GT(known, 0u);
    query2(*ss);
    ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    const std::uint64_t warmChecks = p->motionChecks();
    EXPECT_TRUE(ss->getSolutionPath().check());
    EXPECT_GE(p->knownEdges(), known);

    // The same second query on a fresh planner, and on this one after clear(): both start cold.
    auto fresh = makeSetup(SpaceKind::RealVector);
    query2(*fresh);
    auto f = std::make_shared<OSP>(fresh->getSpaceInformation());
    fresh->setPlanner(f);
    ASSERT_EQ(fresh->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    const std::uint64_t coldChecks = f->motionChecks();
    EXPECT_LT(warmChecks, coldChecks) << "first query " << firstChecks;

    p->clear();
    EXPECT_EQ(p->knownEdges(), 0u);
    ss->getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(p->motionChecks(), coldChecks);
    EXPECT_EQ(p->lastResult().trajectory, f->lastResult().trajectory);

    // clearQuery() forgets the query only.
    const std::uint64_t before = p->knownEdges();
    p->clearQuery();
    EXPECT_EQ(p->knownEdges(), before);
    EXPECT_FALSE(p->executedPath());
}

TEST_F(OmplConventionsTest, ValidStartNextToACollidingVertexConnects) {
    // 16 steps over [0, 10]: no vertex at 5.0; the nearest, (5.33, 5.33), sits in a small
    // obstacle that leaves the start (5, 5) free.
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 10.0);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    const double cx = 10.0 / 15 * 8;  // 5.333: the vertex nearest to the start
    ss->setStateValidityChecker([cx](const ob::State* s) {
        const double* q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return std::hypot(q[0] - cx, q[1] - cx) > 0.2;
    });
    ss->getSpaceInformation()->setStateValidityCheckingResolution(0.002);
    ob::ScopedState<> start(space), goal(space);
    start = std::vector<double>{5.0, 5.0};
    goal = std::vector<double>{9.0, 9.0};
    ss->setStartAndGoalStates(start, goal);
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    p->setAnchorLattice(false);
    p->setStepsPerJoint(16);
    ss->setPlanner(p);

    p->setConnectCandidates(1);  // only the nearest vertex: refused, as before
    EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::INVALID_START);
    p->setConnectCandidates(64);
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    expectEverySegmentValid(ss->getSpaceInformation(), ss->getSolutionPath(), "connected start");

    // Anchored (the default), the start itself is a lattice vertex.
    p->setAnchorLattice(true);
    ss->getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto* lattice = dynamic_cast<const JointLattice*>(p->graph());
    ASSERT_NE(lattice, nullptr);
    const Eigen::VectorXd q0 = lattice->configuration(p->lastResult().trajectory.front());
    EXPECT_NEAR(q0[0], 5.0, 1e-9);
    EXPECT_NEAR(q0[1], 5.0, 1e-9);
}

TEST_F(OmplConventionsTest, TenLinkChainStartOffTheUnanchoredLatticeIsAVertex) {
    // OMPL's KinematicChain start: joint 0 at 0, the others at pi/10 — not a value of a 16-step
    // circle starting at -pi. Anchored, it is a vertex.
    auto space = std::make_shared<ob::CompoundStateSpace>();
    for (int i = 0; i < 10; ++i) space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([](const ob::State*) { return true; });
    std::vector<double> s(10, M_PI / 10);
    s[0] = 0.0;
    std::vector<double> g = s;
    g[0] = 2 * M_PI / 16;  // one lattice step away on joint 0 (marking a far goal in 10-D is issue 10's)
    ob::ScopedState<> start(space), goal(space);
    start = s;
    goal = g;
    ss->setStartAndGoalStates(start, goal);
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    ss->setPlanner(p);
    ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss->getSolutionPath().check());
    const auto* lattice = dynamic_cast<const JointLattice*>(p->graph());
    ASSERT_NE(lattice, nullptr);
    const Eigen::VectorXd q0 = lattice->configuration(p->lastResult().trajectory.front());
    for (int j = 1; j < 10; ++j) EXPECT_NEAR(std::remainder(q0[j] - M_PI / 10, 2 * M_PI), 0.0, 1e-9);
}

// Default steps come from the space: an edge spans about edgeSegments(joints) validity segments of the
// space's own distance, so a joint whose motion the distance weighs twice gets twice the values,
// and a finer checking resolution gives a finer lattice. An explicit steps_per_joint wins.
TEST(StepsFromSpace, FollowTheResolutionAndEachJointsDistanceWeight) {
    auto space = std::make_shared<ob::CompoundStateSpace>();
    auto x = std::make_shared<ob::RealVectorStateSpace>(1), y = std::make_shared<ob::RealVectorStateSpace>(1);
    x->setBounds(0.0, 1.0);
    y->setBounds(0.0, 1.0);
    space->addSubspace(x, 1.0);
    space->addSubspace(y, 2.0);  // moving y by h covers 2h of distance
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State*) { return true; });
    ss.getSpaceInformation()->setStateValidityCheckingResolution(0.01);
    ob::ScopedState<> start(space), goal(space);
    start[0] = start[1] = 0.1;
    goal[0] = goal[1] = 0.9;
    ss.setStartAndGoalStates(start, goal);
    auto p = std::make_shared<OSP>(ss.getSpaceInformation());
    p->setProblemDefinition(ss.getProblemDefinition());
    EXPECT_EQ(p->getStepsPerJoint(), SensorBasedPlanner::kStepsFromSpace);
    EXPECT_THROW(p->latticeSteps(), ompl::Exception);  // needs setup()
    p->setup();
    const double segment = space->getLongestValidSegmentLength();  // 0.01 x extent 3
    const auto expected = [&](double weight) {
        return static_cast<int>(std::ceil(1.0 / (edgeSegments(2) * segment / weight))) + 1;
    };
    const std::vector<int> steps = p->latticeSteps();
    ASSERT_EQ(steps.size(), 2u);
    EXPECT_EQ(steps[0], expected(1.0));
    EXPECT_EQ(steps[1], expected(2.0));
    EXPECT_GT(steps[1], steps[0]);
    ss.getSpaceInformation()->setStateValidityCheckingResolution(0.002);
    ss.getSpaceInformation()->setup();
    p->setup();
    EXPECT_GT(p->latticeSteps()[0], 4 * steps[0]);
    p->setStepsPerJoint(21);
    p->setup();
    EXPECT_EQ(p->latticeSteps(), (std::vector<int>{21, 21}));
    ss.setPlanner(p);
    EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
}

/// OSP's lattice from the space (steps_per_joint = 0) on [0, 1]^@p joints at validity-checking
/// resolution @p resolution, from all 0 (the lattice's first values: no anchoring shift) to all 1;
/// with the space's longest valid segment.
std::pair<std::vector<int>, double> stepsOnUnitCube(unsigned joints, double resolution) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(joints);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State*) { return true; });
    ss.getSpaceInformation()->setStateValidityCheckingResolution(resolution);
    ob::ScopedState<> start(space), goal(space);
    for (unsigned j = 0; j < joints; ++j) {
        start[j] = 0.0;
        goal[j] = 1.0;
    }
    ss.setStartAndGoalStates(start, goal);
    auto p = std::make_shared<OSP>(ss.getSpaceInformation());
    p->setProblemDefinition(ss.getProblemDefinition());
    p->setup();
    return {p->latticeSteps(), space->getLongestValidSegmentLength()};
}

// With more joints an edge spans more segments (edgeSegments()): on ten equal joints three
// times as many as on two (each segment is also longer there: the space's extent grows).
TEST(StepsFromSpace, AreCoarserOnManyJoints) {
    const auto stepsOn = [](unsigned joints) {
        const auto [steps, segment] = stepsOnUnitCube(joints, 0.001);
        const double perUnit = 1.0;
        const int expected = static_cast<int>(std::ceil(1.0 / (edgeSegments(joints) * segment / perUnit))) + 1;
        EXPECT_EQ(steps, std::vector<int>(joints, expected)) << joints << " joints";
        return steps.front();
    };
    EXPECT_EQ(edgeSegments(2), kEdgeSegments);
    EXPECT_EQ(edgeSegments(6), kEdgeSegments);
    EXPECT_EQ(edgeSegments(10), kMaxEdgeSegments);
    EXPECT_GT(edgeSegments(8), edgeSegments(7));
    EXPECT_LT(stepsOn(10), stepsOn(2));
}

// The floor of values per joint: kMinStepsFromSpace up to kManyJoints joints, kMinStepsManyJoints
// beyond, where a coarse resolution asks for fewer values than 8 (here 2 on 12 and 13 joints).
TEST(StepsFromSpace, FloorIsLowerOnManyJoints) {
    const auto stepsOn = [](unsigned joints) {
        const auto [steps, segment] = stepsOnUnitCube(joints, 0.05);
        const int asked = static_cast<int>(std::ceil(1.0 / (edgeSegments(joints) * segment))) + 1;
        return std::make_pair(steps, asked);
    };
    EXPECT_EQ(minStepsFromSpace(kManyJoints), kMinStepsFromSpace);
    EXPECT_EQ(minStepsFromSpace(kManyJoints + 1), kMinStepsManyJoints);
    const auto [twelve, askedTwelve] = stepsOn(12);
    ASSERT_LT(askedTwelve, kMinStepsFromSpace);
    EXPECT_EQ(twelve, std::vector<int>(12, kMinStepsFromSpace));
    const auto [thirteen, askedThirteen] = stepsOn(13);
    ASSERT_LT(askedThirteen, kMinStepsManyJoints);
    EXPECT_EQ(thirteen, std::vector<int>(13, kMinStepsManyJoints));
}

TEST_F(OmplConventionsTest, BadParameterValuesReturnFalseAndKeepTheOldValue) {
    auto ss = makeSetup(SpaceKind::RealVector);
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    auto& params = p->params();
    EXPECT_TRUE(params.setParam("steps_per_joint", "33"));
    for (const char* bad : {"1", "-3", "100000", "4097", "abc", "12abc", "", "99999999999999999999"})
        EXPECT_FALSE(params.setParam("steps_per_joint", bad)) << bad;
    EXPECT_EQ(p->getStepsPerJoint(), 33);
    EXPECT_TRUE(params.setParam("steps_per_joint", "4096"));
    EXPECT_TRUE(params.setParam("steps_per_joint", "0"));  // from the space
    EXPECT_EQ(p->getStepsPerJoint(), SensorBasedPlanner::kStepsFromSpace);
    EXPECT_TRUE(params.setParam("seed", "7"));
    EXPECT_FALSE(params.setParam("seed", "-1"));
    EXPECT_FALSE(params.setParam("seed", "4294967296"));
    EXPECT_EQ(p->getSeed(), 7u);
    EXPECT_FALSE(params.setParam("marking", "sideways"));
    EXPECT_FALSE(params.setParam("solution", "shortest"));
    EXPECT_FALSE(params.setParam("goal_samples", "0"));
    EXPECT_FALSE(params.setParam("connect_candidates", "0"));
    EXPECT_FALSE(params.setParam("anchor_lattice", "maybe"));
    EXPECT_TRUE(params.setParam("anchor_lattice", "false"));
    EXPECT_FALSE(p->getAnchorLattice());
    EXPECT_EQ(params.getParam("steps_per_joint")->getRangeSuggestion(), "0:1:4096");
    // The C++ setters throw, naming the value.
    try {
        p->setStepsPerJoint(100000);
        FAIL() << "accepted 100000";
    } catch (const ompl::Exception& e) {
        EXPECT_NE(std::string(e.what()).find("100000"), std::string::npos) << e.what();
    }
}

TEST_F(OmplConventionsTest, LazyGoalSamplesAreWaitedFor) {
    auto ss = makeSetup(SpaceKind::RealVector);
    auto si = ss->getSpaceInformation();
    auto calls = std::make_shared<std::atomic<int>>(0);
    auto lazy = std::make_shared<ob::GoalLazySamples>(si, [calls](const ob::GoalLazySamples*, ob::State* st) {
        if ((*calls)++ > 0) return false;  // one sample, 100 ms late, then no more
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        double* q = st->as<ob::RealVectorStateSpace::StateType>()->values;
        q[0] = 9.0;
        q[1] = 1.0;
        return true;
    });
    ss->setGoal(lazy);
    auto p = std::make_shared<OSP>(si);
    ss->setPlanner(p);
    ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss->getSolutionPath().check());
    lazy->stopSampling();
}

}  // namespace
}  // namespace sensorplan
