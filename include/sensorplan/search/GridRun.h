#pragma once
/// @file One sensor-based run on a Moving AI grid map (`sensorplan grid`, `sensorplan demo`): the
/// algorithms by name, the run's specification, its checks against the map, and the run itself.
#include <cstdint>
#include <string>
#include <vector>

#include "sensorplan/io/MovingAiMap.h"
#include "sensorplan/search/CellClosingCoverage.h"
#include "sensorplan/search/Marker.h"
#include "sensorplan/search/SearchResult.h"

namespace sensorplan {

/// The algorithms of a grid run (`sensorplan grid --algorithm`).
enum class GridAlgorithm {
    Osp,              ///< find-goal, OSP (ch. 5.4)
    Pdfs,             ///< find-goal, P-DFS (ch. 5.5)
    Dfs,              ///< find-goal, DFS without pruning (ch. 7.3)
    CoverOsp,         ///< cover-goal (every cell a goal), OSP (ch. 7.4.5)
    CoverPdfs,        ///< cover-goal, P-DFS
    CoverPdfsForget,  ///< cover-goal, P-DFS forgetting its tree at each goal (fig. 7-21)
    CellClosing,      ///< cell-closing coverage (ch. 3.3)
    DStarLite,        ///< find-goal, D* Lite (Koenig & Likhachev 2002), the baseline of OSP
};

/// Every algorithm in the order --help lists them (dstar-lite last).
const std::vector<GridAlgorithm>& gridAlgorithms();
const char* toString(GridAlgorithm algorithm);
/// One line for --help.
const char* describe(GridAlgorithm algorithm);
/// True for osp, pdfs, dfs, dstar-lite: they need at least one goal.
bool isFindGoal(GridAlgorithm algorithm);
/// @throws InputError "--algorithm NAME: ..." listing the valid names.
GridAlgorithm parseGridAlgorithm(const std::string& name);

/// A cell, x the column and y the row, both from 0.
struct GridCell {
    int x = 0;
    int y = 0;
    bool operator==(const GridCell& o) const { return x == o.x && y == o.y; }
};

/// "X,Y".
std::string toString(const GridCell& cell);

struct GridRunSpec {
    GridAlgorithm algorithm = GridAlgorithm::Osp;
    GridCell start;
    std::vector<GridCell> goals;                     ///< find-goal only: a goal set, reaching any one ends the run
    MarkingKind marking = MarkingKind::Incremental;  ///< osp, pdfs, dfs and the cover-goal agents
    Preference preference = Preference::RightFrontLeftBack;  ///< cell-closing only
    std::uint64_t seed = 1;                                  ///< cell-closing with Preference::Random
    bool logMoves = false;
};

/// What a run did.
struct GridRunReport {
    GridRunSpec spec;
    /// The run; for cell closing its moves, with reached, unreachable, marks and goalsReached unused.
    SearchResult result;
    /// Cell closing only: closedCells, unreachableCells, unexploredDoors, stop (its moves are in
    /// result). Zero for the other algorithms.
    CellClosingResult cellClosing;
    /// Oracle figure: cells reachable from the start by BFS on the true map (not known to the agent).
    std::uint64_t reachable = 0;
};

/// Checks @p spec against @p map: start and goals inside the map and on passable cells, goals
/// present exactly for find-goal algorithms, no goal twice.
/// @throws InputError naming the option, the coordinates and, for blocked cells, the character.
void validate(const GridRunSpec& spec, const MovingAiMap& map);

/// Validates, then runs the algorithm with a GridSensor on the map's true grid.
GridRunReport runGrid(const MovingAiMap& map, const GridRunSpec& spec);

}  // namespace sensorplan
