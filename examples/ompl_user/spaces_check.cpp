// spaces_check: sensorplan's OSP, PDFS and DFS in ordinary OMPL state spaces, checked the way an
// OMPL user would check any planner: the status, the solution path (PathGeometric::check(), every
// segment's motion in the direction of travel, start and goal), and the planner data (vertices
// valid, edges valid motions, and OMPL's computeEdgeWeights() + a shortest path from the start
// vertex to the goal vertex whose motions are valid). Then a goal walled in (ABORT expected, OMPL
// 1.5's stand-in for "proved unreachable") and a second solve() with a new goal on the same planner.
//
// Exits 1 when any check fails; the table says which.
#include <chrono>
#include <functional>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/util/Console.h>

#include <sensorplan/planners/DFS.h>
#include <sensorplan/planners/OSP.h>
#include <sensorplan/planners/PDFS.h>

#include "common.h"

using namespace ompl_user;

namespace {

struct Box {
    double x0, y0, x1, y1;
    bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};
// Two walls across [0,10]^2: the way from (1,1) to (9,9) snakes round them.
const std::vector<Box> kWalls = {{3.0, 0.0, 3.6, 7.0}, {6.4, 3.0, 7.0, 10.0}};
// A ring round (8,8): nothing outside reaches the goal.
const std::vector<Box> kRing = {{6.5, 6.5, 9.5, 7.5}, {6.5, 8.5, 9.5, 9.5}, {6.5, 6.5, 7.5, 9.5}, {8.5, 6.5, 9.5, 9.5}};

bool freeOf(const std::vector<Box>& boxes, double x, double y) {
    for (const Box& b : boxes)
        if (b.contains(x, y)) return false;
    return true;
}

double wrap(double a) {
    while (a > M_PI) a -= 2 * M_PI;
    while (a <= -M_PI) a += 2 * M_PI;
    return a;
}

struct Case {
    std::string name;
    ob::SpaceInformationPtr si;
    std::vector<double> start, goal;  // copyFromReals order
};

void setStates(const Case& c, const ob::ProblemDefinitionPtr& pdef) {
    ob::ScopedState<> s(c.si->getStateSpace()), g(c.si->getStateSpace());
    c.si->getStateSpace()->copyFromReals(s.get(), c.start);
    c.si->getStateSpace()->copyFromReals(g.get(), c.goal);
    pdef->setStartAndGoalStates(s, g);
}

ob::SpaceInformationPtr finish(const ob::StateSpacePtr& space, ob::StateValidityCheckerFn fn) {
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::move(fn));
    return si;
}

ob::SpaceInformationPtr realVector(unsigned dim, const std::vector<Box>& boxes, bool centreBlock) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
    space->setBounds(0.0, 10.0);
    ob::SpaceInformation* raw = nullptr;
    auto si = std::make_shared<ob::SpaceInformation>(space);
    raw = si.get();
    si->setStateValidityChecker([raw, dim, boxes, centreBlock](const ob::State* s) {
        const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        if (!raw->satisfiesBounds(s) || !freeOf(boxes, v[0], v[1])) return false;
        if (centreBlock) {  // a 4-D block in the middle: no straight line through the centre
            bool inside = true;
            for (unsigned i = 0; i < dim; ++i) inside = inside && v[i] > 4.0 && v[i] < 6.0;
            if (inside) return false;
        }
        return true;
    });
    return si;
}

template <class Space>
ob::SpaceInformationPtr se2Like(std::shared_ptr<Space> space) {
    ob::RealVectorBounds b(2);
    b.setLow(0.0);
    b.setHigh(10.0);
    space->setBounds(b);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    ob::SpaceInformation* raw = si.get();
    si->setStateValidityChecker([raw](const ob::State* s) {
        const auto* st = s->as<ob::SE2StateSpace::StateType>();
        return raw->satisfiesBounds(s) && freeOf(kWalls, st->getX(), st->getY());
    });
    return si;
}

std::vector<Case> makeCases() {
    std::vector<Case> cases;
    cases.push_back({"RealVector(2)", realVector(2, kWalls, false), {1, 1}, {9, 9}});
    cases.push_back({"RealVector(4)", realVector(4, kWalls, true), {1, 1, 1, 1}, {9, 9, 9, 9}});
    {  // three SO2 joints; q0 in [0.4, 1.2] is forbidden, so q0 must go the long way round (through pi)
        auto space = std::make_shared<ob::CompoundStateSpace>();
        for (int i = 0; i < 3; ++i) space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
        auto si = finish(space, [](const ob::State* s) {
            const auto* c = s->as<ob::CompoundState>();
            const double q0 = c->as<ob::SO2StateSpace::StateType>(0)->value;
            const double q1 = c->as<ob::SO2StateSpace::StateType>(1)->value;
            const double q2 = c->as<ob::SO2StateSpace::StateType>(2)->value;
            if (q0 > 0.4 && q0 < 1.2) return false;
            if (q1 > 0.4 && q1 < 1.2 && q2 < 0.0) return false;
            return true;
        });
        cases.push_back({"SO2 x3 chain", si, {0, 0, -0.5}, {1.6, 1.6, 1.6}});
    }
    {  // a slider with a rotating load: x in [4, 6] only passable with theta near pi (across the wrap)
        auto space = std::make_shared<ob::CompoundStateSpace>();
        auto rv = std::make_shared<ob::RealVectorStateSpace>(1);
        rv->setBounds(0.0, 10.0);
        space->addSubspace(rv, 1.0);
        space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
        auto si = finish(space, [](const ob::State* s) {
            const auto* c = s->as<ob::CompoundState>();
            const double x = c->as<ob::RealVectorStateSpace::StateType>(0)->values[0];
            const double th = c->as<ob::SO2StateSpace::StateType>(1)->value;
            if (x < 0.0 || x > 10.0) return false;
            return !(x > 4.0 && x < 6.0 && std::fabs(wrap(th - M_PI)) > 0.6);
        });
        cases.push_back({"RealVector(1)+SO2", si, {1, 0}, {9, 0.5}});
    }
    cases.push_back({"SE2", se2Like(std::make_shared<ob::SE2StateSpace>()), {1, 1, 0}, {9, 9, M_PI / 2}});
    cases.push_back(
        {"Dubins r=0.5", se2Like(std::make_shared<ob::DubinsStateSpace>(0.5)), {1, 1, 0}, {9, 9, M_PI / 2}});
    {
        auto si = se2Like(std::make_shared<ob::DubinsStateSpace>(0.5));
        si->setMotionValidator(std::make_shared<ob::DubinsMotionValidator>(si));
        cases.push_back({"Dubins r=0.5 +DubinsMV", si, {1, 1, 0}, {9, 9, M_PI / 2}});
    }
    cases.push_back(
        {"ReedsShepp r=0.5", se2Like(std::make_shared<ob::ReedsSheppStateSpace>(0.5)), {1, 1, 0}, {9, 9, M_PI / 2}});
    return cases;
}

std::shared_ptr<sensorplan::SensorBasedPlanner> makePlanner(const std::string& name,
                                                            const ob::SpaceInformationPtr& si) {
    std::shared_ptr<sensorplan::SensorBasedPlanner> p;
    if (name == "OSP") p = std::make_shared<sensorplan::OSP>(si);
    if (name == "PDFS") p = std::make_shared<sensorplan::PDFS>(si);
    if (name == "DFS") p = std::make_shared<sensorplan::DFS>(si);
    return p;
}

}  // namespace

int main(int argc, char** argv) {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string steps = argc > 1 ? argv[1] : "16";
    bool allOk = true;
    const std::vector<std::string> planners = {"OSP", "PDFS", "DFS"};

    {
        auto si = realVector(2, kWalls, false);
        auto p = makePlanner("OSP", si);
        std::cout << "OSP parameters:";
        std::map<std::string, std::string> params;
        p->params().getParams(params);
        for (auto& kv : params) std::cout << " " << kv.first << "=" << kv.second;
        std::cout << "\nsteps_per_joint used here: " << steps << "\n\n";
    }

    Table t({"space", "planner", "status", "ms", "states", "length", "check()", "bad segs (rev ok)", "start/goal",
             "PD vertices (invalid)", "PD edges (bad: inf/finite)", "shortest PD path (bad)", "motion checks",
             "verdict"});
    std::vector<std::string> failures;
    for (const Case& c : makeCases()) {
        for (const std::string& pname : planners) {
            c.si->setup();
            auto pdef = std::make_shared<ob::ProblemDefinition>(c.si);
            setStates(c, pdef);
            auto planner = makePlanner(pname, c.si);
            setParamIfPresent(*planner, "steps_per_joint", steps);
            planner->setProblemDefinition(pdef);
            planner->setup();
            const auto t0 = std::chrono::steady_clock::now();
            const ob::PlannerStatus status = planner->solve(10.0);
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            const PathReport pr = checkPath(c.si, pdef);
            const DataReport dr = checkPlannerData(c.si, *planner);
            std::vector<std::string> why;
            if (status != ob::PlannerStatus::EXACT_SOLUTION) why.push_back("status");
            if (pr.present && !pr.checkOk) why.push_back("check()");
            if (pr.badSegments) why.push_back("segments");
            if (pr.present && !(pr.startOk && pr.goalOk)) why.push_back("start/goal");
            if (dr.invalidVertices) why.push_back("PD vertices");
            if (dr.badEdges) why.push_back("PD edges");
            if (!dr.shortestFound) why.push_back("PD no start-goal path");
            if (dr.shortestBad) why.push_back("PD shortest path");
            const bool ok = why.empty();
            std::string verdict = ok ? "ok" : "FAIL:";
            for (auto& w : why) verdict += " " + w;
            if (!ok) {
                allOk = false;
                failures.push_back(c.name + "/" + pname + ": " + verdict);
            }
            t.add({c.name, pname, statusName(status), fmt(ms, 1), std::to_string(pr.states), fmt(pr.length),
                   pr.present ? yesno(pr.checkOk) : "-",
                   std::to_string(pr.badSegments) + " (" + std::to_string(pr.badReverse) + ")",
                   pr.present ? yesno(pr.startOk) + "/" + yesno(pr.goalOk) : "-",
                   std::to_string(dr.vertices) + " (" + std::to_string(dr.invalidVertices) + ")",
                   std::to_string(dr.edges) + " (" + std::to_string(dr.badEdges) + ": " +
                       std::to_string(dr.badEdges - dr.badFiniteEdges) + "/" + std::to_string(dr.badFiniteEdges) + ")",
                   dr.shortestFound ? std::to_string(dr.shortestEdges) + " edges, " + fmt(dr.shortestLength) + " (" +
                                          std::to_string(dr.shortestBad) + ")"
                                    : "none",
                   std::to_string(planner->motionChecks()), verdict});
        }
    }
    std::cout << "Feasible queries ([0,10]^2 walls, SO2 wrap, compound, SE2, Dubins, ReedsShepp):\n";
    t.print();
    std::cout
        << "  bad segs (rev ok): consecutive path states (a,b) failing si->checkMotion(a,b); in brackets those\n"
           "  whose reverse (b,a) passes. PD edges (bad: inf/finite): edges failing checkMotion(u,v), split by the\n"
           "  weight the planner gave them. shortest PD path: Dijkstra after pd.computeEdgeWeights().\n\n";

    // --- a goal walled in, then a new reachable goal on the same planner
    Table u({"planner", "1st query (goal walled in)", "expect ABORT", "proved", "motion checks 1st",
             "2nd query (new goal)", "2nd path ok", "motion checks 2nd", "verdict"});
    for (const std::string& pname : planners) {
        auto si = realVector(2, kRing, false);
        si->setup();
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> s(si->getStateSpace()), g(si->getStateSpace()), g2(si->getStateSpace());
        si->getStateSpace()->copyFromReals(s.get(), {1, 1});
        si->getStateSpace()->copyFromReals(g.get(), {8, 8});
        si->getStateSpace()->copyFromReals(g2.get(), {2, 8});
        pdef->setStartAndGoalStates(s, g);
        auto planner = makePlanner(pname, si);
        setParamIfPresent(*planner, "steps_per_joint", steps);
        planner->setProblemDefinition(pdef);
        const ob::PlannerStatus first = planner->solve(10.0);
        const bool proved = planner->provedUnreachable();
        const long long checks1 = motionChecksOf(*planner);
        pdef->clearGoal();
        pdef->clearSolutionPaths();
        pdef->setGoalState(g2);
        planner->clear();
        const ob::PlannerStatus second = planner->solve(10.0);
        const PathReport pr = checkPath(si, pdef);
        const long long checks2 = motionChecksOf(*planner);
        const bool ok = first == ob::PlannerStatus::ABORT && second == ob::PlannerStatus::EXACT_SOLUTION && pr.ok();
        if (!ok) {
            allOk = false;
            failures.push_back("walled-in goal/" + pname);
        }
        u.add({pname, statusName(first), yesno(first == ob::PlannerStatus::ABORT), yesno(proved),
               std::to_string(checks1), statusName(second), yesno(pr.ok()), std::to_string(checks2),
               ok ? "ok" : "FAIL"});
    }
    std::cout << "Unreachable goal (RealVector(2), goal (8,8) inside a ring), then goal (2,8) on the same planner:\n";
    u.print();

    std::cout << "\n" << (allOk ? "ALL CHECKS PASSED" : "FAILED CHECKS:") << "\n";
    for (auto& f : failures) std::cout << "  " << f << "\n";
    return allOk ? 0 : 1;
}
