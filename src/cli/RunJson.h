#pragma once
/// @file The fields grid's and arm's JSON documents share (GridReport.h, ArmReport.h), written from
/// the agents' one record of a run, SearchResult, so that both spell and order them alike.
#include <nlohmann/json.hpp>

#include "sensorplan/search/SearchResult.h"

namespace sensorplan::cli {

/// reached (null for cover-goal), unreachable, stopped, goals_reached.
inline void addOutcomeFields(nlohmann::ordered_json& j, const SearchResult& r, bool findGoal) {
    j["reached"] = findGoal ? nlohmann::ordered_json(r.reached) : nlohmann::ordered_json(nullptr);
    j["unreachable"] = r.unreachable;
    j["stopped"] = r.stopped;
    j["goals_reached"] = r.goalsReached;
}

/// moves, failed_moves, marks.
inline void addMoveFields(nlohmann::ordered_json& j, const SearchResult& r) {
    j["moves"] = r.moves;
    j["failed_moves"] = r.failedMoves;
    j["marks"] = r.marks;
}

/// Cover-goal: cleaning_moves (the moves made when the last new cell was covered) and proving_moves
/// (the moves after it: proving the cells left unreachable, or giving them up).
inline void addCleaningFields(nlohmann::ordered_json& j, const SearchResult& r) {
    j["cleaning_moves"] = r.cleaningMoves;
    j["proving_moves"] = r.moves - r.cleaningMoves;
}

}  // namespace sensorplan::cli
