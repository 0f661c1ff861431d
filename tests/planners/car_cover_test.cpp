// Cover-goal on a forward-only car (Dubins) past a dead end: OSP and PDFS-FORGET start again at the
// start where the car drives into a vertex with no way on, as a find-goal search does, and claim
// the cells left unreachable only from there. Checked against an oracle: a breadth-first search
// over the car's lattice from the start vertex, each edge taken only when the motion the planner's
// sensor tries that way is valid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "common/CarRoom.h"
#include "sensorplan/cspace/ConfigurationGraph.h"
#include "sensorplan/planners/Goals.h"
#include "sensorplan/planners/PlannerRegistry.h"
#include "sensorplan/planners/SensorBasedPlanner.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
using testing::carRoom;
using testing::expectValidAsTravelled;

/// A grid of @p cells x @p cells task cells over the room's 12 r x 12 r.
CoverageGoal::TaskMap roomCells(int cells, double radius) {
    return [cells, radius](const Eigen::VectorXd& q) -> std::optional<std::size_t> {
        const double side = 12.0 * radius / cells;
        const int cx = static_cast<int>(std::floor(q[0] / side)), cy = static_cast<int>(std::floor(q[1] / side));
        if (cx < 0 || cy < 0 || cx >= cells || cy >= cells) return std::nullopt;
        return static_cast<std::size_t>(cy * cells + cx);
    };
}

/// The cells the car (turning radius 1) can reach from @p start over @p lattice, the planner's car
/// lattice: a breadth-first search that takes an edge u -> v when the planner's sensor allows it
/// that way: a motion valid as driven and no longer than CarLattice::longestMotion(), 1.51 pi
/// times the larger of the radius and the spacing (the largest step of a neighbour in x or y).
std::set<std::size_t> reachableCells(const ob::SpaceInformationPtr& si, const ConfigurationGraph& lattice,
                                     VertexId start, const CoverageGoal::TaskMap& cell) {
    const auto state = [&](VertexId v) {
        const Eigen::VectorXd q = lattice.configuration(v);
        ob::ScopedState<ob::SE2StateSpace> s(si->getStateSpace());
        s->setXY(q[0], q[1]);
        s->setYaw(std::remainder(q[2], 2 * M_PI));
        return s;
    };
    std::vector<VertexId> queue{start}, around;
    double spacing = 0;
    lattice.neighbors(start, around);
    for (VertexId v : around)
        spacing = std::max(
            {spacing, (lattice.configuration(v) - lattice.configuration(start)).head<2>().cwiseAbs().maxCoeff()});
    const double longest = 1.51 * M_PI * std::max(1.0, spacing);
    std::set<VertexId> seen{start};
    std::set<std::size_t> cells;
    for (std::size_t i = 0; i < queue.size(); ++i) {
        const VertexId u = queue[i];
        const ob::ScopedState<ob::SE2StateSpace> a = state(u);
        if (const auto c = cell(lattice.configuration(u))) cells.insert(*c);
        lattice.neighbors(u, around);
        for (VertexId v : around) {
            if (seen.count(v) > 0) continue;
            const ob::ScopedState<ob::SE2StateSpace> b = state(v);
            if (si->distance(a.get(), b.get()) <= longest && si->checkMotion(a.get(), b.get())) {
                seen.insert(v);
                queue.push_back(v);
            }
        }
    }
    return cells;
}

struct Covering {
    std::uint64_t cells = 0;
    std::uint64_t moves = 0;
    bool unreachable = false;
    std::set<std::size_t> reachable;  // the oracle's
};

/// @p name covers the room (@p dubins: a Dubins car, else Reeds-Shepp; radius 1) cut into
/// @p cells x @p cells cells, from heading @p startYaw. Expect the covering path to start at the
/// start, be valid as travelled, and a claim of "unreachable" to hold on the oracle's graph.
Covering cover(const char* name, bool dubins, int cells, double startYaw) {
    auto ss = carRoom(dubins, 1.0, startYaw);
    auto si = ss->getSpaceInformation();
    const CoverageGoal::TaskMap cell = roomCells(cells, 1.0);
    ss->setGoal(std::make_shared<CoverageGoal>(si, cell, static_cast<std::size_t>(cells * cells)));
    ob::PlannerPtr planner = findPlanner(name)->allocate(si);
    ss->setPlanner(planner);
    const std::string who = std::string(name) + (dubins ? " Dubins" : " Reeds-Shepp") + " " + std::to_string(cells) +
                            "x" + std::to_string(cells) + " start yaw " + std::to_string(startYaw);
    Covering c;
    EXPECT_EQ(ss->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION) << who;
    const auto& p = dynamic_cast<const SensorBasedPlanner&>(*planner);
    const auto* lattice = dynamic_cast<const ConfigurationGraph*>(p.graph());
    EXPECT_NE(lattice, nullptr) << who;
    if (lattice == nullptr || p.lastResult().trajectory.empty()) return c;
    const auto& path = ss->getSolutionPath();
    EXPECT_TRUE(si->equalStates(path.getState(0), ss->getProblemDefinition()->getStartState(0))) << who;
    if (dubins) expectValidAsTravelled(si, path, who);
    c.cells = p.coveredCells();
    c.moves = p.lastResult().moves;
    c.unreachable = p.provedUnreachable();
    c.reachable = reachableCells(si, *lattice, p.lastResult().trajectory.front(), cell);
    if (c.unreachable) {
        EXPECT_EQ(c.cells, c.reachable.size()) << who << ": claimed the cells left unreachable";
    }
    std::printf("[ cover    ] %-34s %3llu moves, %2llu of %2zu reachable cells%s\n", who.c_str(),
                static_cast<unsigned long long>(c.moves), static_cast<unsigned long long>(c.cells), c.reachable.size(),
                c.unreachable ? ", the rest claimed unreachable" : "");
    return c;
}

// Setup: the car room (r = 1) cut into 3 x 3 and 4 x 4 cells, the Dubins car starting at headings
// 0 (facing the box), pi / 2 and -2. Expect OSP and PDFS-FORGET to cover every cell the oracle
// reaches wherever P-DFS does (they drove into a vertex facing the box after one cell and stopped
// there), and no claim of "unreachable" the oracle refutes.
TEST(CarCover, DubinsOspAndPdfsForgetCoverPastADeadEnd) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (const int cells : {3, 4})
        for (const double startYaw : {0.0, M_PI / 2, -2.0}) {
            const Covering pdfs = cover("PDFS", true, cells, startYaw);
            for (const char* name : {"OSP", "PDFS-FORGET"}) {
                const Covering c = cover(name, true, cells, startYaw);
                if (pdfs.cells == pdfs.reachable.size()) {
                    EXPECT_EQ(c.cells, c.reachable.size()) << name << " " << cells << "x" << cells << " start yaw "
                                                           << startYaw << ": P-DFS covers every reachable cell";
                }
            }
        }
}

// Setup: the same rooms for a Reeds-Shepp car (it drives both ways: undirected knowledge, the code
// path of a joint lattice). Expect every agent to cover every reachable cell (the oracle's; all of
// them), its claims holding.
TEST(CarCover, ReedsSheppCoversEveryReachableCell) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (const int cells : {3, 4})
        for (const double startYaw : {0.0, M_PI / 2, -2.0})
            for (const char* name : {"OSP", "PDFS", "PDFS-FORGET"}) {
                const Covering c = cover(name, false, cells, startYaw);
                EXPECT_EQ(c.cells, c.reachable.size()) << name << " " << cells << "x" << cells;
            }
}

}  // namespace
}  // namespace sensorplan
