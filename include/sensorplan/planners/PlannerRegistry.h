#pragma once
/// @file Every planner sensorplan offers by name (ours and OMPL's), in one table. Part of
/// sensorplan::planners (OMPL only: no FCL, assimp or yaml-cpp).
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/ProjectionEvaluator.h>

#include "sensorplan/search/Agents.h"
#include "sensorplan/search/Problem.h"

namespace sensorplan {

/// One planner: how it is named and listed, what it is, and how to allocate it.
struct PlannerEntry {
    std::string name;  ///< as displayed and listed: "OSP", "PDFS-FORGET", "RRTConnect"
    /// Ours (a SensorBasedPlanner, searching a graph): the agent it runs; empty for OMPL's planners.
    /// The one table from planner names to agents: the CLI's direct arm runs read it too.
    std::optional<Algorithm> agent;
    bool findGoal = true;                   ///< accepts find-goal problems (a goal state, region, TaskSpaceGoal)
    bool coverGoal = true;                  ///< accepts cover-goal problems (CoverageGoal)
    std::string description;                ///< one line
    ompl::base::PlannerAllocator allocate;  ///< a fresh planner for a space

    bool sensorBased() const { return agent.has_value(); }
    bool accepts(ProblemKind kind) const { return kind == ProblemKind::FindGoal ? findGoal : coverGoal; }
};

/// The table, in listing order: OSP, PDFS, DFS, PDFS-FORGET, DStarLite, then OMPL's RRT, RRTConnect, PRM,
/// LazyPRM, RRTstar, EST, KPIECE1. The sensor-based entries allocate a SensorBasedPlanner that
/// builds its own JointLattice on setup() unless given a graph (SensorBasedPlanner::setGraph).
/// KPIECE1 comes with a projection onto the first two joints (the default projection aborts
/// with this OMPL/Eigen pair); the others are OMPL's defaults.
const std::vector<PlannerEntry>& plannerRegistry();

/// The entry named @p name (case-insensitive), or nullptr: the lookup of a user's name (the CLI
/// says the error, naming its option).
const PlannerEntry* findPlanner(const std::string& name);

/// The registry's names, comma-separated ("OSP, PDFS, DFS, ..."), for messages and help texts.
std::string plannerNameList();
/// The names of the planners accepting @p kind, comma-separated, in registry order.
std::string plannerNameList(ProblemKind kind);

/// The projection the registry's KPIECE1 uses: the first two joints of a joint space (RealVector,
/// SO2 or compounds of them, see JointSpaceMapping), or its only one; cells of 1/20 of their range.
ompl::base::ProjectionEvaluatorPtr makeJointProjection(const ompl::base::StateSpacePtr& space);

/// A fresh planner by name (case-insensitive), as OMPL's own allocators fail: an unknown name is a
/// setup mistake. @throws ompl::Exception "unknown planner 'X' (known: OSP, PDFS, ...)".
ompl::base::PlannerPtr allocatePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si);

}  // namespace sensorplan
