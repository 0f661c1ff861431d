#pragma once
/// @file A Scene posed as an OMPL problem, and planners by name, for comparisons and benchmarks.
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>

#include "sensorplan/planners/ArmValidityChecker.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan {

/// What SceneSetup builds for one scene.
struct OmplScene {
    std::shared_ptr<ompl::geometric::SimpleSetup> setup;
    std::shared_ptr<ArmValidityChecker> checker;  ///< shared by every planner: its count is the "state checks"
};

/// The scene's joint space as an OMPL space (one RealVector or SO2 subspace per joint, in joint
/// order; joints the scene's graph holds fixed get a degenerate range at their start value), the
/// ArmValidityChecker over its world, a motion resolution equal to the scene's (rad or m between
/// checked states), its start state and its goal: a TaskSpaceGoal with every IK solution of the
/// goal cell (the scene's goal vertices), or a CoverageGoal when @p cover.
/// @throws InputError naming the scene file when a find-goal setup is asked of a scene without goal.
OmplScene makeOmplScene(const Scene& scene, bool cover = false);

/// Planner names makePlanner() knows, in the order the CLI lists them.
const std::vector<std::string>& plannerNames();

/// A planner by name: OSP, PDFS, DFS (searching the scene's own graph: its sheets or lattice) or
/// one of OMPL's RRT, RRTConnect, PRM, LazyPRM, RRTstar, EST, KPIECE1 (given a projection onto the
/// first two joints; the default projection aborts with this OMPL/Eigen pair). Case-insensitive.
/// @p scene must outlive the planner. @throws InputError naming the value and the known names.
ompl::base::PlannerPtr makePlanner(const std::string& name, const OmplScene& problem, const Scene& scene);

/// True for OSP, PDFS, DFS (case-insensitive).
bool isSensorBasedPlanner(const std::string& name);

}  // namespace sensorplan
