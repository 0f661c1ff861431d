// The OMPL planners' tie_order: the lattice's neighbour order, which breaks the agents' ties
// (graph: joint 0 first; straight: along the line in joint space from the start to the goal).
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/graph/Graph.h"
#include "sensorplan/planners/DFS.h"
#include "sensorplan/planners/LatticeSizing.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// A free square [0, 1]^2 on a lattice of 11 values per joint, from (0, 0) to (1, 0.4).
std::shared_ptr<og::SimpleSetup> freeSquare() {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([](const ob::State*) { return true; });
    ob::ScopedState<> start(space), goal(space);
    start[0] = 0.0;
    start[1] = 0.0;
    goal[0] = 1.0;
    goal[1] = 0.4;
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

/// The lattice indices of the last solve()'s executed trajectory.
template <class P>
std::vector<std::vector<int>> executedIndices(const P& p) {
    const auto* lattice = dynamic_cast<const JointLattice*>(p.graph());
    EXPECT_NE(lattice, nullptr);
    std::vector<std::vector<int>> out;
    if (lattice)
        for (VertexId v : p.lastResult().trajectory) out.push_back(lattice->indices(v));
    return out;
}

class TieOrderTest : public ::testing::Test {
  protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

// Setup: a free square, OSP and PDFS with each tie order. Expect "graph" to move joint 0 all the way
// first (10 steps, then 4 of joint 1) and "straight" to interleave the joints as the line does: after
// every step no joint's share done is ahead of another's by more than one of its steps. Both take
// the 14 steps of a shortest path.
TEST_F(TieOrderTest, StraightInterleavesTheJointsGraphMovesJointZeroFirst) {
    for (const std::string order : {"graph", "straight"}) {
        auto ss = freeSquare();
        auto p = std::make_shared<OSP>(ss->getSpaceInformation());
        p->setStepsPerJoint(11);
        ASSERT_TRUE(p->params().setParam("tie_order", order));
        ss->setPlanner(p);
        ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION) << order;
        const std::vector<std::vector<int>> path = executedIndices(*p);
        ASSERT_EQ(path.size(), 15u) << order;
        EXPECT_EQ(path.front(), (std::vector<int>{0, 0}));
        EXPECT_EQ(path.back(), (std::vector<int>{10, 4}));
        if (order == "graph") {
            EXPECT_EQ(path[10], (std::vector<int>{10, 0}));
            continue;
        }
        for (const std::vector<int>& at : path) {
            const double done0 = at[0] / 10.0, done1 = at[1] / 4.0;
            EXPECT_LE(done0 - done1, 1 / 10.0 + 1e-12) << at[0] << ", " << at[1];
            EXPECT_LE(done1 - done0, 1 / 4.0 + 1e-12) << at[0] << ", " << at[1];
        }
        EXPECT_TRUE(dynamic_cast<const JointLattice&>(*p->graph()).ordersAlongLine());
    }
}

// Setup: a goal of two states (GoalStates), then a goal of one. Expect "straight" to keep the graph
// order for the two (no one line to follow) and to follow the line for the one.
TEST_F(TieOrderTest, SeveralGoalStatesKeepTheGraphOrder) {
    for (unsigned goals : {2u, 1u}) {
        auto ss = freeSquare();
        auto gs = std::make_shared<ob::GoalStates>(ss->getSpaceInformation());
        ob::ScopedState<> g(ss->getStateSpace());
        g[0] = 1.0;
        g[1] = 0.4;
        gs->addState(g);
        g[1] = 1.0;
        if (goals == 2) gs->addState(g);
        ss->setGoal(gs);
        auto p = std::make_shared<PDFS>(ss->getSpaceInformation());
        p->setStepsPerJoint(11);
        p->setTieOrder("straight");
        ss->setPlanner(p);
        ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(dynamic_cast<const JointLattice&>(*p->graph()).ordersAlongLine(), goals == 1);
    }
}

// Setup: OSP with "straight" on the free square; a first query, then a second to (0.2, 1) on the
// same planner, then clear() and the second again. Expect the second query to keep the first's
// order (what was learnt is indexed by it) and the one after clear() to take its own line, as a
// fresh planner would: the same moves.
TEST_F(TieOrderTest, TheOrderIsTheFirstQuerysUntilClear) {
    auto ss = freeSquare();
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    p->setStepsPerJoint(11);
    p->setTieOrder("straight");
    ss->setPlanner(p);
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto& first = dynamic_cast<const JointLattice&>(*p->graph());
    const VertexId start = first.id({0, 0});
    const JointLattice line1 = first.alongLine(start, first.id({10, 4}));
    const JointLattice line2 = first.alongLine(start, first.id({2, 10}));
    const auto orderAt = [](const Graph& g, VertexId v) {
        std::vector<VertexId> n;
        g.neighbors(v, n);
        return n;
    };
    const VertexId probe = first.id({1, 1});
    ASSERT_NE(orderAt(line1, probe), orderAt(line2, probe));
    EXPECT_EQ(orderAt(*p->graph(), probe), orderAt(line1, probe));
    ob::ScopedState<> g(ss->getStateSpace());
    g[0] = 0.2;
    g[1] = 1.0;
    ss->setGoalState(g);
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(orderAt(*p->graph(), probe), orderAt(line1, probe));
    p->clear();
    ss->getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(orderAt(*p->graph(), probe), orderAt(line2, probe));
    auto fresh = freeSquare();
    fresh->setGoalState(g);
    auto f = std::make_shared<OSP>(fresh->getSpaceInformation());
    f->setStepsPerJoint(11);
    f->setTieOrder("straight");
    fresh->setPlanner(f);
    ASSERT_EQ(fresh->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(p->lastResult().trajectory, f->lastResult().trajectory);
}

// Expect the parameter to read back (auto by default), to take the three names, and to refuse another
// one (setParam false; the setter throws naming the value).
TEST_F(TieOrderTest, TheParameterTakesAutoGraphOrStraight) {
    auto ss = freeSquare();
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    EXPECT_EQ(p->getTieOrder(), "auto");
    EXPECT_EQ(p->params().getParam("tie_order")->getRangeSuggestion(), "auto,graph,straight");
    EXPECT_TRUE(p->params().setParam("tie_order", "auto"));
    EXPECT_EQ(p->getTieOrder(), "auto");
    EXPECT_TRUE(p->params().setParam("tie_order", "straight"));
    EXPECT_EQ(p->getTieOrder(), "straight");
    EXPECT_TRUE(p->params().setParam("tie_order", " graph "));
    EXPECT_EQ(p->getTieOrder(), "graph");
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // (the refusal is logged as an error)
    EXPECT_FALSE(p->params().setParam("tie_order", "diagonal"));
    EXPECT_EQ(p->getTieOrder(), "graph");
    try {
        p->setTieOrder("diagonal");
        ADD_FAILURE() << "no exception";
    } catch (const ompl::Exception& e) {
        EXPECT_NE(std::string(e.what()).find("unknown tie_order 'diagonal' (expected auto, graph or straight)"),
                  std::string::npos)
            << e.what();
    }
}

// Expect auto to mean straight for P-DFS and DFS on a lattice of continuous (SO2) joints only: graph
// for OSP and D* Lite there, and graph for every agent as soon as one joint is bounded.
TEST_F(TieOrderTest, AutoIsStraightForDepthFirstAgentsOnSo2Chains) {
    const JointLimits so2 = JointLimits::unlimited();
    const JointLimits bounded = JointLimits::bounded(0.0, 1.0);
    const JointLattice chain({so2, so2, so2}, 8), mixed({so2, bounded, so2}, 8);
    for (Algorithm a : {Algorithm::Pdfs, Algorithm::Dfs}) {
        EXPECT_EQ(resolveTieOrder(TieOrder::Auto, a, chain), TieOrder::Straight);
        EXPECT_EQ(resolveTieOrder(TieOrder::Auto, a, mixed), TieOrder::Graph);
    }
    for (Algorithm a : {Algorithm::Osp, Algorithm::DStarLite, Algorithm::PdfsForget})
        EXPECT_EQ(resolveTieOrder(TieOrder::Auto, a, chain), TieOrder::Graph);
    for (TieOrder fixed : {TieOrder::Graph, TieOrder::Straight})
        EXPECT_EQ(resolveTieOrder(fixed, Algorithm::Osp, mixed), fixed);
}

/// Three SO2 joints from (0, 0, 0) to (2, 1, -0.5) rad, every state valid.
std::shared_ptr<og::SimpleSetup> freeSo2Chain() {
    auto space = std::make_shared<ob::CompoundStateSpace>();
    for (int i = 0; i < 3; ++i) space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([](const ob::State*) { return true; });
    ob::ScopedState<> start(space), goal(space);
    const double to[3] = {2.0, 1.0, -0.5};
    for (unsigned i = 0; i < 3; ++i) {
        start[i] = 0.0;
        goal[i] = to[i];
    }
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

// Setup: the free SO2 chain, each planner at its default tie order and again with the order auto
// stands for. Expect the same executed trajectory: P-DFS's and DFS's along the line, OSP's in graph
// order (so the default lattice of P-DFS orders along the line and OSP's does not).
TEST_F(TieOrderTest, TheDefaultOnAnSo2ChainIsStraightForPdfsAndGraphForOsp) {
    auto run = [](auto planner, const char* order) {
        auto ss = freeSo2Chain();
        planner = std::make_shared<typename decltype(planner)::element_type>(ss->getSpaceInformation());
        planner->setStepsPerJoint(16);
        if (order) planner->setTieOrder(order);
        ss->setPlanner(planner);
        EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
        const auto* lattice = dynamic_cast<const JointLattice*>(planner->graph());
        EXPECT_NE(lattice, nullptr);
        return std::make_pair(planner->lastResult().trajectory, lattice && lattice->ordersAlongLine());
    };
    const auto pdfs = run(std::shared_ptr<PDFS>(), nullptr);
    EXPECT_TRUE(pdfs.second);
    EXPECT_EQ(pdfs.first, run(std::shared_ptr<PDFS>(), "straight").first);
    const auto dfs = run(std::shared_ptr<DFS>(), nullptr);
    EXPECT_TRUE(dfs.second);
    EXPECT_EQ(dfs.first, run(std::shared_ptr<DFS>(), "straight").first);
    const auto osp = run(std::shared_ptr<OSP>(), nullptr);
    EXPECT_FALSE(osp.second);
    EXPECT_EQ(osp.first, run(std::shared_ptr<OSP>(), "graph").first);
    EXPECT_NE(osp.first, run(std::shared_ptr<OSP>(), "straight").first);
}

}  // namespace
}  // namespace sensorplan
