#pragma once
/// @file What `sensorplan grid` reads and prints around a grid run (sensorplan/runs/GridRun.h):
/// cells given as X,Y, the JSON document and the summary.
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "sensorplan/io/MovingAiMap.h"
#include "sensorplan/runs/GridRun.h"

namespace sensorplan::cli {

/// Parses "X,Y" (two integers, no spaces) given to @p option.
/// @throws InputError naming the option and the value.
GridCell parseCell(const std::string& text, const std::string& option);

/// The JSON document of `sensorplan grid --json` (field names are a contract, see DESIGN.md).
/// Without @p withArrays the trajectory and the attempts are null, in their places (writeJson's head).
nlohmann::ordered_json toJson(const GridRunReport& report, const MovingAiMap& map, bool withArrays = true);

/// Writes toJson(report, map).dump(), byte for byte, with the trajectory and the attempts written
/// as they are read instead of built first: as a document they cost about 80 bytes per entry
/// (and the text as much again), more than the whole run.
void writeJson(std::ostream& out, const GridRunReport& report, const MovingAiMap& map);

/// The short human-readable summary of `sensorplan grid` without --json.
void printSummary(std::ostream& out, const GridRunReport& report, const MovingAiMap& map);

}  // namespace sensorplan::cli
