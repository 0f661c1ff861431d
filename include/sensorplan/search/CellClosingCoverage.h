#pragma once
/// @file Cell-closing coverage of a 4-connected grid with an unexplored-door counter (ch. 3.3).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sensorplan/core/Parsed.h"
#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/SearchResult.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan {

/// Tie-break among equally-visited admissible neighbours (ch. 3.3.2 "arbitrary preference scheme").
enum class Preference {
    RightFrontLeftBack,  ///< r-f-l-b, relative to the current heading (initial heading: north)
    NorthSouthWestEast,  ///< absolute N-S-W-E (compass names as in GridGraph: north is y - 1)
    Random,              ///< uniformly random, seeded
};

/// Why a cell-closing run ended.
enum class CellClosingStop {
    DoorsExhausted,  ///< the unexplored-door counter reached 0: the thesis's termination (complete coverage)
    NoCandidate,     ///< every neighbour of the current cell is off the grid, unreachable or closed
    Trapped,         ///< no unknown cell borders the open cells the robot can still walk: it would wander forever
    Interrupted,     ///< CellClosingOptions::shouldStop returned true
};

/// What the robot knows at one instant; handed to CellClosingOptions::observer (tests, pictures).
/// A cell is unknown when visits() == 0 and !unreachable(). Valid only during the callback.
class CellClosingView {
  public:
    CellClosingView(const std::vector<std::uint32_t>& visits, const std::vector<std::uint8_t>& flags, VertexId current,
                    std::int64_t unexploredDoors)
        : visits_(visits), flags_(flags), current_(current), unexploredDoors_(unexploredDoors) {}

    static constexpr std::uint8_t kUnreachableFlag = 1;
    static constexpr std::uint8_t kClosedFlag = 2;

    std::uint32_t visits(VertexId v) const { return visits_[v]; }
    bool unreachable(VertexId v) const { return (flags_[v] & kUnreachableFlag) != 0; }
    bool closed(VertexId v) const { return (flags_[v] & kClosedFlag) != 0; }
    VertexId current() const { return current_; }
    std::int64_t unexploredDoors() const { return unexploredDoors_; }

  private:
    const std::vector<std::uint32_t>& visits_;
    const std::vector<std::uint8_t>& flags_;
    VertexId current_;
    std::int64_t unexploredDoors_;
};

struct CellClosingOptions {
    Preference preference = Preference::RightFrontLeftBack;
    std::uint64_t seed = 1;  ///< for Preference::Random
    bool logAttempts = false;
    /// Apply closing criteria 1 and 2 (false: plain least-visited coverage, for comparison).
    bool closeCells = true;
    /// Polled before every attempt; returning true stops the run (result.stopped).
    std::function<bool()> shouldStop;
    /// Optional live counters (moves, failedMoves).
    SearchProgress* progress = nullptr;
    /// Called once after the start cell is entered and once after every attempt (after the
    /// closing checks of a cell entered). Time spent in it counts as planning time.
    std::function<void(const CellClosingView&)> observer;
};

/// What a cell-closing run did: the moves (RunRecord) and the closing bookkeeping.
struct CellClosingResult : RunRecord {
    std::uint64_t closedCells = 0;       ///< cells closed by criteria 1 and 2 at termination
    std::uint64_t unreachableCells = 0;  ///< cells found unreachable (one failed move each)
    std::int64_t unexploredDoors = 0;    ///< the door counter at termination (0 on complete coverage)
    CellClosingStop stop = CellClosingStop::DoorsExhausted;
};

/// Ch. 3.3: from the current cell, drop neighbours that are off the grid, unreachable or closed,
/// move to the least-visited of the rest (unknown = 0 visits; ties by the preference scheme). One
/// failed move makes the target cell unreachable (the assumption of ch. 3.3.1: obstacles fill
/// cells; with cut edges it is false and coverage may be incomplete). On entering a cell, closing
/// criteria 1 (three of four neighbours unreachable or closed, off-grid counting as unreachable)
/// and 2 (two adjacent neighbours unreachable or closed and the opposite corner visited, open and
/// not unreachable) are applied to (a) its neighbours, (b) its corner cells, (c) its neighbours
/// again; the current cell is never closed. The unexplored-door counter starts at the number of
/// in-grid neighbours of the start and follows rules 1 and 2 (rule 1 read as: count up the doors
/// to cells of unknown status -- not to cells already known unreachable -- and down those to
/// visited cells); it always equals the number of adjacent (visited, unknown) cell pairs. The
/// r-f-l-b scheme starts heading north (the thesis names no initial heading). Terminates when the
/// counter reaches zero (complete coverage), or with result.stop telling why not: no admissible neighbour
/// (NoCandidate), or - a safeguard the thesis does not need under its assumption - no unknown cell reachable through
/// the open visited cells (Trapped, checked after a stretch of moves that taught nothing new), or shouldStop.
/// @throws std::invalid_argument when @p start is not a cell of @p grid.
CellClosingResult runCellClosing(const GridGraph& grid, Sensor& sensor, VertexId start,
                                 const CellClosingOptions& options = {});

/// Reads a preference's name (toString's) or that name without its dashes: "r-f-l-b" / "rflb",
/// "n-s-w-e" / "nswe", "random". The scheme, or the reason "unknown cell-closing preference scheme
/// 'NAME' (expected r-f-l-b, n-s-w-e or random)". Never throws.
Parsed<Preference> parsePreference(const std::string& name);
const char* toString(Preference preference);
const char* toString(CellClosingStop stop);

}  // namespace sensorplan
