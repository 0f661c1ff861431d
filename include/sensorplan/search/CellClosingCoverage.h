#pragma once
/// @file Cell-closing coverage of a 4-connected grid with an unexplored-door counter (ch. 3.3).
#include <cstdint>
#include <functional>
#include <string>

#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/SearchResult.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan {

/// Tie-break among equally-visited admissible neighbours (ch. 3.3.2 "arbitrary preference scheme").
enum class Preference {
    RightFrontLeftBack,  ///< r-f-l-b, relative to the current heading (initial heading: north, y-1)
    NorthSouthWestEast,  ///< absolute N-S-W-E, north being y-1
    Random,              ///< uniformly random, seeded
};

struct CellClosingOptions {
    Preference preference = Preference::RightFrontLeftBack;
    std::uint64_t seed = 1;  ///< for Preference::Random
    bool logAttempts = false;
    std::function<bool()> shouldStop;
};

struct CellClosingResult : SearchResult {
    std::uint64_t closedCells = 0;       ///< cells closed by criteria 1 and 2 at termination
    std::uint64_t unreachableCells = 0;  ///< cells found unreachable (one failed move each)
    std::int64_t unexploredDoors = 0;    ///< the door counter at termination (0 on complete coverage)
};

/// Ch. 3.3: from the current cell, drop neighbours that are off the grid, unreachable or closed,
/// move to the least-visited of the rest (ties by the preference scheme). One failed move makes
/// the target cell unreachable (assumption 2 of ch. 3.3.1: obstacles fill cells). On entering a
/// cell, closing criteria 1 and 2 are applied to (a) its neighbours, (b) its corner cells, (c) its
/// neighbours again. Terminates when the unexplored-door counter (rules 1 and 2) reaches zero,
/// or when no admissible neighbour is left.
CellClosingResult runCellClosing(const GridGraph& grid, Sensor& sensor, VertexId start,
                                 const CellClosingOptions& options = {});

/// Parses "r-f-l-b" / "rflb", "n-s-w-e" / "nswe", "random". @throws std::invalid_argument naming the value.
Preference parsePreference(const std::string& name);
const char* toString(Preference preference);

}  // namespace sensorplan
