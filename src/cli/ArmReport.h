#pragma once
/// @file The JSON documents of an arm run (`plan --json`, `cover --json`): the CLI's, as grid's are
/// (GridReport.h). Both read the agents' one record of a run, SearchResult (moves, failed_moves,
/// marks, goals_reached, visited_vertices, trajectory), beside their own world's fields.
#include <nlohmann/json.hpp>

#include "sensorplan/runs/ArmRun.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan::cli {

/// A sensor-based run's document (the field names are a contract: `plan --help`, `cover --help` and
/// README.md list them): scene, name, planner, problem, marking, arm, graph, vertices, start_vertex,
/// reached (null for coverage), unreachable, stopped, goals_reached, moves, failed_moves, marks,
/// state_checks, motion_checks, plan_seconds, wall_seconds, visited_vertices; cover-goal adds
/// covered_cells, reachable_cells, mapped_cells and unreachable_cells (mapped cells the finished run
/// proved unreachable; null when stopped); then joint_names, start_configuration (the scene's start
/// as written; the arm moves from it to trajectory[0], the start vertex, by a checked straight
/// motion) and last the trajectory [[q...]...] (the configurations of the vertices occupied, start
/// vertex first: moves + 1 entries).
nlohmann::ordered_json agentRunJson(const ArmRunRecord& record, const Scene& scene);

/// One of OMPL's planners' document: scene, name, planner, problem, reached (exact solution),
/// approximate, unreachable (always false), stopped, seed (ArmRunRecord::seed), state_checks,
/// motion_checks, plan_seconds, path_length, joint_names, start_configuration, trajectory (the
/// path's states, start_configuration first).
nlohmann::ordered_json omplRunJson(const ArmRunRecord& record, const Scene& scene);

/// agentRunJson or omplRunJson, as the record's planner is.
nlohmann::ordered_json armRunJson(const ArmRunRecord& record, const Scene& scene);

}  // namespace sensorplan::cli
