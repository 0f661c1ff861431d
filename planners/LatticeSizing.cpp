#include "sensorplan/planners/LatticeSizing.h"

#include <algorithm>
#include <cmath>

#include <stdexcept>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/util/Exception.h>

#include "sensorplan/core/Angles.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/planners/JointSpaceMapping.h"

namespace sensorplan {

namespace ob = ompl::base;

namespace {

long double idCount(const std::vector<int>& steps) {
    long double ids = 1;
    for (int s : steps) ids *= s;
    return ids;
}

/// The distance of turning on the spot by pi at (0, 0, 0) in @p space (an SE2 or a car's space).
double halfTurn(const ob::StateSpace& space) {
    ob::State* a = space.allocState();
    ob::State* b = space.allocState();
    auto* sa = a->as<ob::SE2StateSpace::StateType>();
    auto* sb = b->as<ob::SE2StateSpace::StateType>();
    sa->setXY(0, 0);
    sa->setYaw(0);
    sb->setXY(0, 0);
    sb->setYaw(-kPi);  // SO2's range is [-pi, pi)
    const double d = space.distance(a, b);
    space.freeState(a);
    space.freeState(b);
    return d;
}

/// The values of a car lattice's axis of @p extent whose quarter turn of @p turn spans @p cells cells.
double carValues(double extent, double turn, int cells) {
    return std::round(extent * cells / turn) + 1;
}

}  // namespace

double carTurningRadius(const ob::StateSpacePtr& space) {
    // Measured with the space's own distance: a half turn on the spot against the same space's of
    // radius 1 (both scale with it).
    std::shared_ptr<ob::StateSpace> unit;
    if (dynamic_cast<const ob::DubinsStateSpace*>(space.get()))
        unit = std::make_shared<ob::DubinsStateSpace>(1.0);
    else if (dynamic_cast<const ob::ReedsSheppStateSpace*>(space.get()))
        unit = std::make_shared<ob::ReedsSheppStateSpace>(1.0);
    else
        return 0;
    const double radius = halfTurn(*space) / halfTurn(*unit);
    return radius > 0 && std::isfinite(radius) ? radius : 0;
}

CarLatticeSize carLatticeSize(const ob::StateSpacePtr& space, const JointSpaceMapping& mapping, double spacing) {
    CarLatticeSize size;
    const std::vector<JointLimits>& limits = mapping.limits();
    if (limits.size() != 3 || limits[0].continuous || limits[1].continuous || !limits[2].continuous) return size;
    const double radius = carTurningRadius(space);
    if (!(radius > 0)) return size;
    const double turn = spacing * radius;  // how far a quarter turn goes ahead and aside
    const double extent[2] = {limits[0].hi - limits[0].lo, limits[1].hi - limits[1].lo};
    const double smaller = std::min(extent[0], extent[1]);
    if (smaller > 0 && std::isfinite(smaller) && turn > smaller) {
        // (a radius within the bounds whose turn, spacing times it, is not: a forward-only car's slack)
        const std::string bounds =
            "its bounds (" + formatNumber(extent[0], 4) + " x " + formatNumber(extent[1], 4) + ")";
        size.refused =
            "steps_per_joint = 0 on a car's space: its turning radius " + formatNumber(radius, 4) +
            (radius > smaller ? " is larger than " + bounds + ", so"
                              : " fits " + bounds + ", but at " + formatNumber(spacing, 4) + " times the radius") +
            " no quarter turn of the car's lattice (" + formatNumber(turn, 4) +
            " ahead and aside) fits inside them; a sampling planner may still find a path, or "
            "steps_per_joint > 0 gives a joint lattice";
    }
    // The fewest cells per quarter turn that give the smaller extent kCarValuesAcross values (one
    // where the radius is small against the world: the lattice of before, a cell per turn).
    if (size.refused.empty() && smaller > 0 && std::isfinite(smaller))
        while (carValues(smaller, turn, size.turnCells) < kCarValuesAcross) ++size.turnCells;
    // No cells finer than the validity checker resolves: edgeSegments() of its segments, as SE2's
    // translation gets (and at most kMaxCarSteps values).
    const double segment = space->getLongestValidSegmentLength();
    const double finest = segment > 0 && std::isfinite(segment) ? edgeSegments(3) * segment : 0;
    size.steps.assign(3, kCarHeadings);
    for (std::size_t j = 0; j < 2; ++j) {
        const double values = carValues(extent[j], turn, size.turnCells);
        double most = kMaxCarSteps;
        if (finest > 0 && extent[j] > 0 && std::isfinite(extent[j]))
            most = std::clamp(std::ceil(extent[j] / finest) + 1, double(kCarValuesAcross), most);
        size.steps[j] = static_cast<int>(std::clamp(values, double(kMinCarSteps), most));
        if (!(values <= most))
            size.note += std::string(size.note.empty() ? "" : "; ") + (j == 0 ? "x" : "y") + ": " +
                         formatNumber(std::min(values, 1e18), 10) + " values capped at " + formatNumber(most, 10) +
                         (most < kMaxCarSteps ? " (the validity resolution's)" : "");
    }
    if (!size.note.empty())
        size.note = "steps_per_joint = 0 on a car's space: its turning radius " + formatNumber(radius, 4) +
                    " is small against its bounds (" + formatNumber(extent[0], 4) + " x " + formatNumber(extent[1], 4) +
                    "); a lattice a turn apart would be too large (" + size.note +
                    "), so its quarter turns are arcs of radius " + formatNumber(radius, 4) +
                    " with straight stretches between, and passages narrower than a cell may be missed";
    return size;
}

bool carLattice(const ob::StateSpacePtr& space, const JointSpaceMapping& mapping, int stepsPerJoint) {
    return stepsPerJoint == 0 && !carLatticeSize(space, mapping, kCarSpacing).steps.empty();
}

double edgeSegments(std::size_t joints) {
    const double extra = joints > kFineJoints ? static_cast<double>(joints - kFineJoints) : 0.0;
    return std::min(kEdgeSegments + extra, kMaxEdgeSegments);
}

int minStepsFromSpace(std::size_t joints) {
    return joints > kManyJoints ? kMinStepsManyJoints : kMinStepsFromSpace;
}

Eigen::VectorXd limitsCentre(const std::vector<JointLimits>& limits) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(limits.size()));
    for (std::size_t j = 0; j < limits.size(); ++j)
        q[static_cast<Eigen::Index>(j)] = limits[j].continuous ? 0.0 : 0.5 * (limits[j].lo + limits[j].hi);
    return q;
}

std::vector<int> latticeSteps(const ob::StateSpacePtr& space, const JointSpaceMapping& mapping, int stepsPerJoint,
                              const Eigen::VectorXd& at, double carSpacing) {
    const std::vector<JointLimits>& limits = mapping.limits();
    if (stepsPerJoint != 0) return std::vector<int>(limits.size(), stepsPerJoint);
    if (CarLatticeSize car = carLatticeSize(space, mapping, carSpacing); !car.steps.empty()) return car.steps;
    const double segment = space->getLongestValidSegmentLength();
    const Eigen::VectorXd& q = at;
    ob::ScopedState<> a(space), b(space);  // freed on every way out
    mapping.fromVector(q, a.get());
    const int fewest = minStepsFromSpace(limits.size());
    std::vector<int> steps(limits.size(), fewest);
    for (std::size_t j = 0; j < limits.size(); ++j) {
        const JointLimits& l = limits[j];
        const double range = l.continuous ? kTwoPi : l.hi - l.lo;
        if (!(range > 0) || !std::isfinite(range)) continue;
        // Distance per unit of this joint, measured with a small move from q.
        const Eigen::Index k = static_cast<Eigen::Index>(j);
        Eigen::VectorXd moved = q;
        const double delta = 1e-3 * range;
        moved[k] = (l.continuous || q[k] + delta <= l.hi) ? q[k] + delta : q[k] - delta;
        mapping.fromVector(moved, b.get());
        const double perUnit = space->distance(a.get(), b.get()) / delta;
        if (!(perUnit > 0) || !std::isfinite(perUnit) || !(segment > 0)) continue;
        const double spacing = edgeSegments(limits.size()) * segment / perUnit;
        const double values = l.continuous ? std::ceil(range / spacing) : std::ceil(range / spacing) + 1;
        steps[j] = static_cast<int>(std::clamp(values, double(fewest), double(kMaxLatticeSteps)));
    }
    // Ids must fit the lattice: thin every joint alike until they do (JointLattice refuses the
    // thinnest lattice that still does not).
    while (idCount(steps) >= static_cast<long double>(JointLattice::kIdLimit) &&
           !std::all_of(steps.begin(), steps.end(), [](int s) { return s <= kMinLatticeSteps; }))
        for (int& s : steps) s = std::max(kMinLatticeSteps, s * 3 / 4);
    return steps;
}

std::string latticeTooLarge(int stepsPerJoint, const std::vector<int>& steps) {
    const long double ids = idCount(steps);
    if (ids < static_cast<long double>(JointLattice::kIdLimit)) return "";
    return "steps_per_joint = " + std::to_string(stepsPerJoint) + " on " + std::to_string(steps.size()) +
           " joints gives " + formatNumber(static_cast<double>(ids), 3) +
           " lattice vertices, more than the 2^62 a lattice can number (their knowledge alone, " +
           std::to_string(sizeof(std::uint32_t) * 3) + " bytes a vertex, would take " +
           formatNumber(static_cast<double>(ids) * 12 / (1u << 30), 3) + " GiB); use fewer steps_per_joint";
}

std::shared_ptr<const JointLattice> anchoredLattice(const JointSpaceMapping& mapping, std::vector<int> steps,
                                                    const Eigen::VectorXd* anchor, const std::string& owner) {
    try {
        // The one anchoring rule, cspace's (scenes with graph.anchor: start use it too).
        if (anchor)
            return std::make_shared<JointLattice>(sensorplan::anchoredLattice(mapping.limits(), steps, *anchor));
        return std::make_shared<JointLattice>(mapping.limits(), steps);
    } catch (const std::invalid_argument& e) {
        throw ompl::Exception(owner + ": cannot build the joint lattice: " + e.what());
    }
}

const char* toString(TieOrder order) {
    switch (order) {
        case TieOrder::Straight:
            return "straight";
        case TieOrder::Auto:
            return "auto";
        case TieOrder::Graph:
            break;
    }
    return "graph";
}

TieOrder resolveTieOrder(TieOrder order, Algorithm algorithm, const JointLattice& lattice) {
    if (order != TieOrder::Auto) return order;
    if (algorithm != Algorithm::Pdfs && algorithm != Algorithm::Dfs) return TieOrder::Graph;
    for (const JointLimits& joint : lattice.limits())
        if (!joint.continuous) return TieOrder::Graph;
    return TieOrder::Straight;
}

std::optional<TieOrder> parseTieOrder(const std::string& name) {
    for (TieOrder order : {TieOrder::Graph, TieOrder::Straight, TieOrder::Auto})
        if (name == toString(order)) return order;
    return std::nullopt;
}

std::shared_ptr<const JointLattice> tieOrdered(std::shared_ptr<const JointLattice> lattice, TieOrder order,
                                               const JointSpaceMapping& mapping, const ob::ProblemDefinition* pdef) {
    if (order != TieOrder::Straight || !lattice || !pdef || pdef->getStartStateCount() == 0) return lattice;
    const ob::State* goal = nullptr;
    if (const auto* one = dynamic_cast<const ob::GoalState*>(pdef->getGoal().get()))
        goal = one->getState();
    else if (const auto* some = dynamic_cast<const ob::GoalStates*>(pdef->getGoal().get()))
        goal = some->getStateCount() == 1 ? some->getState(0) : nullptr;
    if (!goal) return lattice;
    const Eigen::VectorXd from = mapping.toVector(pdef->getStartState(0));
    const Eigen::VectorXd to = mapping.toVector(goal);
    if (!from.allFinite() || !to.allFinite()) return lattice;  // solve() says what is wrong with them
    return std::make_shared<JointLattice>(lattice->alongLine(lattice->nearest(from), lattice->nearest(to)));
}

}  // namespace sensorplan
