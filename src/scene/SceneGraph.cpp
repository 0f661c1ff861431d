/// @file Scene::Impl's task grid, graph (sheets or lattice), task cells and goal.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "SceneImpl.h"
#include "sensorplan/core/Error.h"

namespace sensorplan {

using scene_detail::jointsText;
using scene_detail::kNoLatticeCell;
using scene_detail::limitsText;
using scene_detail::listText;
using scene_detail::pointText;

void Scene::Impl::buildGrid(const SceneSpec& spec) {
    try {
        grid.emplace(spec.gridCentred
                         ? TaskGrid::centredOn(spec.gridOrigin, spec.gridWidth, spec.gridHeight, spec.cellSize)
                         : TaskGrid(spec.gridWidth, spec.gridHeight, spec.gridOrigin, spec.cellSize));
    } catch (const std::invalid_argument& e) {
        spec.gridWhere.fail(e.what());
    }
    planeZ = spec.planeZ;
    heightTolerance = spec.heightTolerance;
    coverOrientation = spec.coverOrientation;
}

void Scene::Impl::buildGraph(const SceneSpec& spec) {
    graphType = spec.graph;
    if (spec.graph == SceneGraphType::Sheets)
        buildSheets(spec);
    else
        buildLattice(spec);
    if (vertexCount() == 0)
        spec.graphWhere.fail(
            "the graph has no vertices: no task cell centre of task_grid is within the arm's reach "
            "and joint limits");
    buildCells(spec);
}

void Scene::Impl::buildCells(const SceneSpec& spec) {
    if (vertexCount() > maxGraphVertices) {  // a lattice (a sheet graph that large was refused)
        // Each vertex's cell on first ask: the same forward kinematics as the eager maps below.
        lazyCells = std::make_unique<scene_detail::LazyCells>(
            [this](VertexId v) { return taskCell(armJoints(configGraph->configuration(v))); });
        std::vector<double> steps(spec.steps.begin(), spec.steps.end());
        notEnumerated = spec.stepsWhere.prefix() + "the lattice of " +
                        formatNumber(static_cast<double>(vertexCount()), 3) + " vertices (steps " + listText(steps) +
                        ") is larger than the " + std::to_string(maxGraphVertices) +
                        " whose task cells a scene computes at load";
        return;
    }
    // The scene's task map is forward kinematics, safe to call on every hardware thread: on a
    // lattice of 2 M vertices this is most of the load time. A serial chain's lattice is walked
    // link frame by link frame (LatticeCells.h), giving the same cells at a fraction of the cost.
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    if (armType == ArmType::Serial && spec.graph == SceneGraphType::Lattice && grid->cellCount() < kNoLatticeCell) {
        const auto& lattice = static_cast<const JointLattice&>(*configGraph);
        const std::vector<std::uint32_t> cells = scene_detail::latticeToolCells(
            *chain, lattice, active, start, [this](const Eigen::Vector3d& p) { return cellUnder(p); }, threads);
        groups = TaskGroups(grid->cellCount(), lattice.idBound());
        for (std::size_t v = 0; v < cells.size(); ++v)
            if (cells[v] != kNoLatticeCell) groups.add(v, cells[v]);
        if (coverOrientation) keepOrientedCells();  // the other maps go through taskCell, which checks it
    } else {
        groups = *configGraph->taskGroups([this](const Eigen::VectorXd& c) { return taskCell(armJoints(c)); },
                                          grid->cellCount(), {}, threads);
    }
    const auto& cells = groups.groups();
    if (std::all_of(cells.begin(), cells.end(), [](const auto& g) { return g.empty(); }))
        spec.gridWhere.fail("no configuration of the graph puts the tool in any of the " +
                            std::to_string(grid->cellCount()) + " task cells (at the task plane's height" +
                            (coverOrientation ? std::string(", oriented as cover.orientation") : std::string()) +
                            "): nothing to reach or cover");
}

void Scene::Impl::keepOrientedCells() {
    TaskGroups kept(groups.cellCount(), configGraph->idBound());
    for (VertexId v = 0; v < configGraph->idBound(); ++v) {
        const std::optional<std::size_t> c = groups.cellOf(v);
        if (c && coverOrientation->satisfiedBy(toolFrame(configuration(v)).linear())) kept.add(v, *c);
    }
    groups = std::move(kept);
}

Eigen::AlignedBox3d Scene::Impl::goalBox() const {
    if (goal.positionTolerance) {
        const Eigen::Vector3d r = Eigen::Vector3d::Constant(*goal.positionTolerance);
        return Eigen::AlignedBox3d(goal.position - r, goal.position + r);
    }
    const Eigen::Vector2d c = grid->center(goal.cell);
    const double h = grid->cellSize() / 2;
    return Eigen::AlignedBox3d(Eigen::Vector3d(c.x() - h, c.y() - h, planeZ - heightTolerance),
                               Eigen::Vector3d(c.x() + h, c.y() + h, planeZ + heightTolerance));
}

void Scene::Impl::forEachVertexNear(const Eigen::AlignedBox3d& box, const std::function<void(VertexId)>& f) const {
    const auto* lattice = dynamic_cast<const JointLattice*>(configGraph.get());
    if (!lattice || chain->dof() != static_cast<int>(limits.size())) {
        for (VertexId v = 0; v < configGraph->idBound(); ++v)
            if (configGraph->isVertex(v)) f(v);
        return;
    }
    // Bounded as the load-time map is: a goal near which more settings lie than a few times the
    // vertices a scene maps at load (or more goal vertices than that) is refused, not walked for hours.
    scene_detail::NearWalkLimits bound;
    bound.maxVisits = kNearWalkVisitsPerVertex * maxGraphVertices;
    bound.maxNear = maxGraphVertices;
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<VertexId> near;
    try {
        near = scene_detail::latticeVerticesNear(*chain, *lattice, active, start, box, bound, threads);
    } catch (const std::length_error& e) {
        throw InputError((notEnumerated.empty() ? std::string("the lattice") : notEnumerated) +
                         "; the goal's vertices are found by a walk that skips the joint settings out of the "
                         "goal's reach, but " +
                         e.what() + ": give a joint goal (goal: {joints: [...]}), or use fewer steps");
    }
    for (VertexId v : near)
        if (configGraph->isVertex(v)) f(v);
}

std::vector<VertexId> Scene::Impl::poseGoalVertices() const {
    std::vector<VertexId> out;
    forEachVertexNear(goalBox(), [&](VertexId v) {
        const Eigen::VectorXd q = configuration(v);
        const Eigen::Vector3d p = toolPoint(q);
        const bool there = goal.positionTolerance ? (p - goal.position).norm() <= *goal.positionTolerance
                                                  : cellUnder(p) == std::optional<std::size_t>(goal.cell);
        if (there && (!goal.orientation || goal.orientation->satisfiedBy(toolFrame(q).linear()))) out.push_back(v);
    });
    return out;
}

void Scene::Impl::requireEnumeratedCells(const std::string& what, const std::string& instead) const {
    if (!lazyCells) return;
    throw InputError(notEnumerated + "; " + what +
                     " needs the task cell of every vertex: " + (instead.empty() ? std::string() : instead + ", or ") +
                     "use fewer steps (at most " + std::to_string(maxGraphVertices) + " vertices)");
}

void Scene::Impl::buildSheets(const SceneSpec& spec) {
    const std::size_t dof = spec.links.size();
    const bool planarOk = spec.arm == ArmType::Planar && (dof == 2 || dof == 3);
    if (!planarOk && spec.arm != ArmType::Scara)
        spec.graphWhere.fail(std::string("type sheets needs a 2- or 3-link planar arm or a scara (the thesis's IK "
                                         "sheets, ch. 4.3-4.4); this is a ") +
                             std::to_string(dof) + "-joint " + toString(spec.arm) + " arm: use type: lattice");
    if (spec.arm == ArmType::Scara) {
        const Eigen::Vector3d zAxis = spec.base.linear().col(2);
        if (!zAxis.isApprox(Eigen::Vector3d::UnitZ(), 1e-9))
            spec.baseWhere.fail(
                "a scara on sheets must stand upright (its task plane is the world's x-y plane); "
                "only a yaw is allowed in rpy");
    }
    if (spec.sheets.phiSamples != PlanarArm::kDefaultPhiSamples && dof != 3)
        spec.graphWhere.fail("phi_samples is for 3-link arms only");
    const std::uint64_t sheetCount = dof == 3 ? 2 * static_cast<std::uint64_t>(spec.sheets.phiSamples) : 2;
    if (static_cast<std::uint64_t>(grid->cellCount()) * sheetCount > maxGraphVertices)
        spec.gridWhere.fail("graph too large: " + std::to_string(grid->cellCount()) + " task cells x " +
                            std::to_string(sheetCount) + " sheets may give more than the " +
                            std::to_string(maxGraphVertices) + " vertices a scene may hold; use fewer cells");
    try {
        if (spec.arm == ArmType::Planar) {
            configGraph = std::make_unique<SheetGraph>(*grid, *planar, spec.sheets);
            for (std::size_t i = 0; i < dof; ++i) active.push_back(static_cast<int>(i));
        } else {
            const Eigen::Matrix3d r = spec.base.linear();
            sheetYaw = std::atan2(r(1, 0), r(0, 0));
            JointLimits t1 = spec.links[0].limits;
            if (t1.continuous)
                t1 = JointLimits::unlimited(t1.lo + sheetYaw);
            else
                t1 = JointLimits::bounded(t1.lo + sheetYaw, t1.hi + sheetYaw);
            const PlanarArm arm({spec.links[0].length, spec.links[1].length}, {t1, spec.links[1].limits},
                                Eigen::Vector2d(spec.base.translation().head<2>()));
            configGraph = std::make_unique<SheetGraph>(*grid, arm, spec.sheets);
            active = {0, 1};
        }
    } catch (const std::invalid_argument& e) {
        spec.graphWhere.fail(e.what());
    }
}

void Scene::Impl::buildLattice(const SceneSpec& spec) {
    const std::size_t dof = spec.links.size();
    std::vector<JointLimits> lim;
    std::vector<int> steps;
    for (std::size_t i = 0; i < dof; ++i) {
        if (spec.steps[i] < 2) continue;
        active.push_back(static_cast<int>(i));
        lim.push_back(spec.links[i].limits);
        steps.push_back(spec.steps[i]);
    }
    if (active.empty())
        spec.stepsWhere.fail(
            "every joint has 1 step (held at its start value): the lattice would have one vertex "
            "and nothing could move; give the joints that should move 2 or more steps");
    try {
        if (spec.anchorAtStart) {  // shifted so that the start is a vertex (start is set: fromYaml)
            Eigen::VectorXd q(static_cast<Eigen::Index>(active.size()));
            for (std::size_t k = 0; k < active.size(); ++k) q[static_cast<Eigen::Index>(k)] = start[active[k]];
            configGraph = std::make_unique<JointLattice>(anchoredLattice(lim, steps, q));
        } else {
            configGraph = std::make_unique<JointLattice>(lim, steps);
        }
    } catch (const std::invalid_argument& e) {
        spec.stepsWhere.fail(e.what());
    }
}

void Scene::Impl::failPoseGoal(const SceneSpec& spec) const {
    std::size_t there = 0;
    double best = std::numeric_limits<double>::infinity();
    forEachVertexNear(goalBox(), [&](VertexId v) {
        const Eigen::VectorXd q = configuration(v);
        const Eigen::Vector3d p = toolPoint(q);
        if (goal.positionTolerance ? (p - goal.position).norm() > *goal.positionTolerance
                                   : cellUnder(p) != std::optional<std::size_t>(goal.cell))
            return;
        ++there;
        if (goal.orientation) best = std::min(best, goal.orientation->error(toolFrame(q).linear()));
    });
    const std::string where = goal.positionTolerance
                                  ? "within " + formatNumber(*goal.positionTolerance) + " m of " +
                                        listText({goal.position.x(), goal.position.y(), goal.position.z()})
                                  : "in task cell " + grid->describe(goal.cell) + " (within the height band)";
    if (there == 0) spec.goalWhere.fail("no graph vertex puts the tool " + where + ", so the graph has no goal vertex");
    spec.goalOrientationWhere.fail(std::to_string(there) + " graph vertices put the tool " + where +
                                   ", but none within " + formatNumber(goal.orientation->angle) +
                                   " rad of the orientation (the nearest is " + formatNumber(best, 4) +
                                   " rad off): no goal vertex; widen tolerance.angle or refine graph.steps");
}

void Scene::Impl::buildGoal(const SceneSpec& spec) {
    goal.kind = spec.goal;
    const Where& at = spec.goalWhere;
    if (spec.goal == SceneGoal::Kind::None) return;
    if (spec.goal == SceneGoal::Kind::TaskPoint) {
        goal.point = spec.goalPoint;
        const std::optional<std::size_t> c = grid->cellOf(goal.point);
        if (!c) {
            const Eigen::Vector2d lo = grid->origin();
            const Eigen::Vector2d hi = lo + grid->cellSize() * Eigen::Vector2d(grid->width(), grid->height());
            at.fail(pointText(goal.point) + " lies outside the task grid (x in [" + formatNumber(lo.x()) + ", " +
                    formatNumber(hi.x()) + "), y in [" + formatNumber(lo.y()) + ", " + formatNumber(hi.y()) + "))");
        }
        goal.cell = *c;
        goal.positionTolerance = spec.goalPositionTolerance;
        goal.orientation = spec.goalOrientation;
        goal.position = Eigen::Vector3d(goal.point.x(), goal.point.y(), spec.goalHasZ ? spec.goalZ : planeZ);
        if (spec.goalHasZ && !goal.positionTolerance && std::abs(spec.goalZ - planeZ) > heightTolerance)
            at.fail("z = " + formatNumber(spec.goalZ) + " is off the task plane band z = " + formatNumber(planeZ) +
                    " +- " + formatNumber(heightTolerance) +
                    " (without tolerance.position the goal is the task cell holding [x, y] on the task plane)");
        if (goal.orientation || goal.positionTolerance || coverOrientation) {
            goalVertices = poseGoalVertices();
            if (goalVertices.empty()) failPoseGoal(spec);
            return;
        }
        if (lazyCells)  // the cell's vertices without every vertex's cell: those the walk finds, checked as taskCell
            forEachVertexNear(goalBox(), [&](VertexId v) {
                if (taskCell(configuration(v)) == c) goalVertices.push_back(v);
            });
        else
            goalVertices = groups.group(*c);
        if (goalVertices.empty())
            at.fail(pointText(goal.point) + " (task cell " + grid->describe(*c) + ", centre " +
                    pointText(grid->center(*c)) + ") is out of reach: " +
                    (graphType == SceneGraphType::Sheets
                         ? std::string("no IK solution inside the joint limits")
                         : std::string("no lattice vertex puts the tool in that cell (within the height band)")) +
                    ", so the graph has no goal vertex");
        return;
    }
    goal.joints = spec.goalJoints;
    for (Eigen::Index i = 0; i < goal.joints.size(); ++i) {
        const std::size_t j = static_cast<std::size_t>(i);
        Where w = at;
        w.field += "[" + std::to_string(i) + "]";
        if (!limits[j].contains(goal.joints[i]))
            w.fail("joint " + jointNames[j] + " = " + formatNumber(goal.joints[i]) + " is outside its limits " +
                   limitsText(limits[j]));
        if (std::find(active.begin(), active.end(), static_cast<int>(i)) == active.end() &&
            std::abs(goal.joints[i] - start[i]) > 1e-9)
            w.fail("joint " + jointNames[j] + " is held at its start value " + formatNumber(start[i]) +
                   " by the graph, so the goal cannot ask " + formatNumber(goal.joints[i]));
    }
    const VertexId v = nearestVertex(goal.joints);
    if (v == kNoVertex) at.fail(jointsText(goal.joints) + " is out of reach: the graph has no vertex");
    goalVertices = {v};
}

}  // namespace sensorplan
