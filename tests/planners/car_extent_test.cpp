// A car's lattice (Dubins, Reeds-Shepp) at steps_per_joint = 0 follows the world's extent as well
// as the turning radius (LatticeSizing.h: carLatticeSize()): where the radius is large against the
// bounds a quarter turn spans several cells, so the world has kCarValuesAcross values across. On a
// 10 x 10 world of three boxes with r = 3 a spacing of r (4 values across) left OSP and P-DFS a
// lattice without a path (they proved it in milliseconds) where RRTConnect solved Reeds-Shepp. A
// radius larger than the world is refused, saying so; a tiny one is capped, saying so.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "common/CarRoom.h"
#include "sensorplan/graph/Graph.h"
#include "sensorplan/planners/LatticeSizing.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

struct Box {
    double x0, y0, x1, y1;
};

/// outside37's world: 10 x 10, three closed boxes. Its start (1, 1, 0) faces a corridor between two
/// boxes 1 wide (5 < x < 6), the one way out for a forward-only car of r = 3.
const std::vector<Box> kOutsideBoxes = {{3, 3, 5, 7}, {6, 0, 7, 4}, {6, 6, 8, 7}};
/// The same world with the box below the corridor moved to the top left: a Dubins car of r = 3
/// drives east, turns left and north to the goal.
const std::vector<Box> kOpenedBoxes = {{3, 3, 5, 7}, {0.5, 8, 2, 9.5}, {6, 6, 8, 7}};

std::shared_ptr<og::SimpleSetup> smallWorld(bool dubins, double radius, const std::vector<Box>& boxes,
                                            std::array<double, 3> goal = {9, 9, M_PI / 2}, double side = 10) {
    ob::StateSpacePtr space = dubins ? ob::StateSpacePtr(std::make_shared<ob::DubinsStateSpace>(radius))
                                     : std::make_shared<ob::ReedsSheppStateSpace>(radius);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(side);
    space->as<ob::SE2StateSpace>()->setBounds(bounds);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    const ob::SpaceInformation* si = ss->getSpaceInformation().get();
    ss->setStateValidityChecker([si, boxes](const ob::State* s) {
        const auto* q = s->as<ob::SE2StateSpace::StateType>();
        if (!si->satisfiesBounds(s)) return false;
        for (const Box& b : boxes)
            if (q->getX() >= b.x0 && q->getX() <= b.x1 && q->getY() >= b.y0 && q->getY() <= b.y1) return false;
        return true;
    });
    ob::ScopedState<ob::SE2StateSpace> from(space), to(space);
    from->setXY(1, 1);
    from->setYaw(0);
    to->setXY(goal[0], goal[1]);
    to->setYaw(goal[2]);
    ss->setStartAndGoalStates(from, to);
    return ss;
}

std::shared_ptr<SensorBasedPlanner> setUp(const std::shared_ptr<og::SimpleSetup>& ss, bool osp = true) {
    auto si = ss->getSpaceInformation();
    std::shared_ptr<SensorBasedPlanner> p =
        osp ? std::shared_ptr<SensorBasedPlanner>(std::make_shared<OSP>(si)) : std::make_shared<PDFS>(si);
    p->setProblemDefinition(ss->getProblemDefinition());
    p->setup();
    return p;
}

/// A lattice vertex's indices, read from Graph::describe() ("[x, y, heading]").
std::array<int, 3> indicesOf(const Graph& g, VertexId v) {
    std::array<int, 3> at{};
    EXPECT_EQ(std::sscanf(g.describe(v).c_str(), "[%d, %d, %d]", &at[0], &at[1], &at[2]), 3) << g.describe(v);
    return at;
}

/// Captures OMPL's messages at @p level and above while it lives.
struct CapturedLog : ompl::msg::OutputHandler {
    explicit CapturedLog(ompl::msg::LogLevel level) : previous(ompl::msg::getLogLevel()) {
        ompl::msg::useOutputHandler(this);
        ompl::msg::setLogLevel(level);
    }
    ~CapturedLog() override {
        ompl::msg::restorePreviousOutputHandler();
        ompl::msg::setLogLevel(previous);
    }
    void log(const std::string& text, ompl::msg::LogLevel, const char*, int) override { all += text + "\n"; }
    ompl::msg::LogLevel previous;
    std::string all;
};

TEST(CarExtent, ALargeRadiusGetsQuarterTurnsOfSeveralCells) {
    // r = 3 and 5 on 10 x 10: 11 values across (a spacing of 1), quarter turns of 3 and 5 cells; r =
    // 1 keeps a cell per turn (11 values), r = 0.3 too (33 values: 10 / 0.3 + 1 = 34 is finer than
    // the validity resolution resolves, ATinyRadiusIsCappedSayingSo).
    for (const bool dubins : {false, true}) {
        EXPECT_EQ(setUp(smallWorld(dubins, 3, kOutsideBoxes))->latticeSteps(), (std::vector<int>{11, 11, 4}));
        EXPECT_EQ(setUp(smallWorld(dubins, 5, kOutsideBoxes))->latticeSteps(), (std::vector<int>{11, 11, 4}));
        EXPECT_EQ(setUp(smallWorld(dubins, 1, kOutsideBoxes))->latticeSteps(), (std::vector<int>{11, 11, 4}));
    }
    EXPECT_EQ(setUp(smallWorld(false, 0.3, kOutsideBoxes))->latticeSteps(), (std::vector<int>{33, 33, 4}));
    // The neighbours of a vertex inside: a cell straight ahead and back, and quarter turns 3 cells
    // ahead (or back) and 3 aside, the heading turned by one of its four values.
    auto p = setUp(smallWorld(false, 3, {}));
    const Graph& g = *p->graph();
    std::vector<VertexId> all, nbrs;
    g.vertices(all);
    std::size_t inside = 0;
    for (VertexId v : all) {
        const std::array<int, 3> at = indicesOf(g, v);
        if (at[0] < 3 || at[1] < 3 || at[0] > 7 || at[1] > 7) continue;
        ++inside;
        g.neighbors(v, nbrs);
        ASSERT_EQ(nbrs.size(), 6u) << g.describe(v);
        std::set<std::pair<int, int>> straight, turns;
        for (VertexId w : nbrs) {
            const std::array<int, 3> to = indicesOf(g, w);
            const int dx = to[0] - at[0], dy = to[1] - at[1], dh = ((to[2] - at[2]) % 4 + 4) % 4;
            if (dh == 0) {
                EXPECT_EQ(std::abs(dx) + std::abs(dy), 1) << g.describe(v) << " " << g.describe(w);
                straight.insert({dx, dy});
            } else {
                EXPECT_TRUE(dh == 1 || dh == 3) << g.describe(v) << " " << g.describe(w);
                EXPECT_EQ(std::abs(dx), 3) << g.describe(v) << " " << g.describe(w);
                EXPECT_EQ(std::abs(dy), 3) << g.describe(v) << " " << g.describe(w);
                turns.insert({dx, dy});
            }
        }
        EXPECT_EQ(straight.size(), 2u) << g.describe(v);
        EXPECT_EQ(turns.size(), 4u) << g.describe(v);
    }
    EXPECT_EQ(inside, 5u * 5u * 4u);
}

/// OSP's or P-DFS's solution of @p ss: EXPECTs it exact and valid in the direction travelled.
void expectSolved(const std::shared_ptr<og::SimpleSetup>& ss, bool osp, const std::string& who) {
    auto si = ss->getSpaceInformation();
    ob::PlannerPtr p = osp ? ob::PlannerPtr(std::make_shared<OSP>(si)) : std::make_shared<PDFS>(si);
    ss->setPlanner(p);
    const ob::PlannerStatus status = ss->solve(30.0);
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << who << " " << p->getName();
    testing::expectValidAsTravelled(si, ss->getSolutionPath(), who + " " + p->getName());
}

TEST(CarExtent, ReedsSheppOfALargeRadiusSolvedInTheSmallWorld) {
    // outside37's problem: RRTConnect's raw paths 20.6-26 (bench/se2_defaults, small-3-boxes);
    // OSP and P-DFS proved a lattice of 4 values across without a path.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (const bool osp : {true, false}) expectSolved(smallWorld(false, 3, kOutsideBoxes), osp, "ReedsShepp r=3");
}

TEST(CarExtent, DubinsOfALargeRadiusSolvedInTheOpenedWorld) {
    // On outside37's world a Dubins car of r = 3 has one way out of its start, a corridor 1 wide
    // between x = 5 and 6 that no lattice column of spacing 1 runs in; RRTConnect gave only
    // approximate solutions there. With that box moved: east, a quarter turn, north (OSP: 14.7).
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (const bool osp : {true, false}) {
        expectSolved(smallWorld(true, 3, kOpenedBoxes), osp, "Dubins r=3 goal (9, 9, pi/2)");
        expectSolved(smallWorld(true, 3, kOpenedBoxes, {1, 5, -M_PI / 2}), osp, "Dubins r=3 goal (1, 5, -pi/2)");
    }
}

TEST(CarExtent, ARadiusLargerThanTheWorldIsRefusedSayingSo) {
    for (const bool dubins : {false, true})
        for (const bool osp : {true, false}) {
            auto ss = smallWorld(dubins, 20, {});
            auto si = ss->getSpaceInformation();
            auto p = osp ? std::shared_ptr<SensorBasedPlanner>(std::make_shared<OSP>(si)) : std::make_shared<PDFS>(si);
            ss->setPlanner(p);
            CapturedLog log(ompl::msg::LOG_WARN);
            for (int repeat = 0; repeat < 2; ++repeat) {
                EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::ABORT) << p->getName();
                EXPECT_EQ(p->stopReason(), StopReason::BadInput) << p->getName();
                EXPECT_FALSE(p->provedUnreachable()) << p->getName();
            }
            EXPECT_NE(log.all.find(p->getName() + ": steps_per_joint = 0 on a car's space: its turning radius 20 "
                                                  "is larger than its bounds (10 x 10)"),
                      std::string::npos)
                << log.all;
            EXPECT_NE(log.all.find("no quarter turn of the car's lattice"), std::string::npos) << log.all;
        }
}

TEST(CarExtent, ARadiusWithinTheWorldWhoseTurnIsNotIsNotSaidLarger) {
    // A forward-only car's lattice turns at 1.05 r (kCarSpacingOffAxis): r = 9.8 fits 10 x 10, its
    // quarter turn of 10.29 does not. The refusal said "its turning radius 9.8 is larger than its
    // bounds (10 x 10)".
    auto ss = smallWorld(true, 9.8, {});
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    ss->setPlanner(p);
    CapturedLog log(ompl::msg::LOG_WARN);
    EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::ABORT);
    EXPECT_EQ(p->stopReason(), StopReason::BadInput);
    EXPECT_EQ(log.all.find("is larger than its bounds"), std::string::npos) << log.all;
    EXPECT_NE(log.all.find("its turning radius 9.8 fits its bounds (10 x 10), but at 1.05 times the radius no quarter "
                           "turn of the car's lattice (10.29 ahead and aside) fits inside them"),
              std::string::npos)
        << log.all;
}

TEST(CarExtent, ATinyRadiusIsCappedSayingSo) {
    // r = 1e-4 on 10 x 10 would want 100,001 values across: capped where a cell spans two of the
    // validity checker's segments (as SE2's translation; 33 values at OMPL's default resolution),
    // and at kMaxCarSteps (256) under a fine resolution; said either way.
    const std::string tiny =
        "OSP: steps_per_joint = 0 on a car's space: its turning radius 0.0001 is small against "
        "its bounds (10 x 10); a lattice a turn apart would be too large (x: 100001 values "
        "capped at ";
    {
        CapturedLog log(ompl::msg::LOG_WARN);
        const std::vector<int> steps = setUp(smallWorld(false, 1e-4, {}))->latticeSteps();
        ASSERT_EQ(steps.size(), 3u);
        EXPECT_EQ(steps[1], steps[0]);
        EXPECT_GE(steps[0], kCarValuesAcross);
        EXPECT_LT(steps[0], 100);
        EXPECT_NE(log.all.find(tiny + std::to_string(steps[0]) + " (the validity resolution's)"), std::string::npos)
            << log.all;
    }
    CapturedLog log(ompl::msg::LOG_WARN);
    auto fine = smallWorld(false, 1e-4, {});
    fine->getSpaceInformation()->setStateValidityCheckingResolution(1e-6);
    EXPECT_EQ(setUp(fine)->latticeSteps(), (std::vector<int>{kMaxCarSteps, kMaxCarSteps, kCarHeadings}));
    EXPECT_NE(log.all.find(tiny + std::to_string(kMaxCarSteps) + ";"), std::string::npos) << log.all;
}

TEST(CarExtent, TheCarRoomsKeepACellPerTurn) {
    // The car tests' rooms (12 r across) and OMPL's demo (18 x 18 at r = 1) have kCarValuesAcross
    // values and more a turn apart: their lattices are those of before.
    for (const double radius : {0.5, 1.0, 2.0})
        EXPECT_EQ(setUp(testing::carRoom(false, radius, 0.0, 0.0))->latticeSteps(), (std::vector<int>{13, 13, 4}));
}

}  // namespace
}  // namespace sensorplan
