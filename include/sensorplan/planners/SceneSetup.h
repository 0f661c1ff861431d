#pragma once
/// @file A Scene posed as an OMPL problem, and planners by name, for comparisons and benchmarks.
/// Part of sensorplan::arm (FCL, assimp, yaml-cpp); the planner table itself is PlannerRegistry.h.
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>

#include "sensorplan/planners/ArmMotionValidator.h"
#include "sensorplan/planners/ArmValidityChecker.h"
#include "sensorplan/scene/Scene.h"
#include "sensorplan/search/Problem.h"

namespace sensorplan {

/// What SceneSetup builds for one scene.
struct OmplScene {
    std::shared_ptr<ompl::geometric::SimpleSetup> setup;
    std::shared_ptr<ArmValidityChecker> checker;  ///< the states OMPL's planners sample or connect
    std::shared_ptr<ArmMotionValidator> motions;  ///< every motion: CollisionWorld::motionFree
};

/// The scene's joint space as an OMPL space (one RealVector or SO2 subspace per joint, in joint
/// order; joints the scene's graph holds fixed get a degenerate range at their start value), the
/// ArmValidityChecker over its world, an ArmMotionValidator at the scene's resolution (rad or m between
/// checked states, CollisionWorld::motionFree), its start state and its goal: a TaskSpaceGoal with every IK solution of
/// the goal cell (the scene's goal vertices) for ProblemKind::FindGoal, or a CoverageGoal over the task cells for
/// ProblemKind::CoverGoal.
/// @throws std::logic_error for a find-goal setup of a scene without goal (check Scene::hasGoal()).
OmplScene makeOmplScene(const Scene& scene, ProblemKind kind = ProblemKind::FindGoal);

/// The names of the registry's find-goal planners (plannerRegistry(), every entry but
/// PDFS-FORGET), in registry order: OSP, PDFS, DFS, RRT, RRTConnect, PRM, LazyPRM, RRTstar, EST,
/// KPIECE1. makePlanner() also knows PDFS-FORGET (cover-goal).
const std::vector<std::string>& plannerNames();

/// A planner by name (case-insensitive): allocatePlanner() on the problem's space; a sensor-based
/// one (OSP, PDFS, DFS, PDFS-FORGET) then searches the scene's own graph (its sheets or lattice),
/// connecting start and goal states to their nearest vertex only (connect_candidates 1), as the scene
/// connects its start.
/// @p scene must outlive the planner. @throws ompl::Exception (allocatePlanner's) naming the value and
/// the known names: look a user's name up with findPlanner() first.
ompl::base::PlannerPtr makePlanner(const std::string& name, const OmplScene& problem, const Scene& scene);

/// True for the registry's sensor-based planners: OSP, PDFS, DFS, PDFS-FORGET (case-insensitive).
bool isSensorBasedPlanner(const std::string& name);

}  // namespace sensorplan
