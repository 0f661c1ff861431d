#pragma once
/// @file One sensor-based run on a Moving AI grid map (`sensorplan grid`, `sensorplan demo`): the
/// algorithms by name, the run's specification, its checks against the map, and the run itself.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sensorplan/io/MovingAiMap.h"
#include "sensorplan/search/CellClosingCoverage.h"
#include "sensorplan/search/Marker.h"
#include "sensorplan/search/Problem.h"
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
/// The problem @p algorithm solves: find-goal (osp, pdfs, dfs, dstar-lite) or cover-goal.
ProblemKind problemKind(GridAlgorithm algorithm);
/// The algorithm named @p name ("osp", "cover-pdfs-forget", "cell-closing", ...), or nothing.
std::optional<GridAlgorithm> gridAlgorithmNamed(const std::string& name);
/// Every name, comma-separated, for messages and help.
std::string gridAlgorithmNames();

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
    std::vector<GridCell> goals;            ///< find-goal only: a goal set, reaching any one ends the run
    MarkingKind marking = kDefaultMarking;  ///< osp, pdfs, dfs and the cover-goal agents
    Preference preference = Preference::RightFrontLeftBack;  ///< cell-closing only
    std::uint64_t seed = 1;                                  ///< cell-closing with Preference::Random
    bool logMoves = false;
    /// Seconds after which the run stops (result.stopped), 0 for none; the agents poll it between
    /// moves and inside their marking loops.
    double timeLimit = 0.0;
    /// cover-osp, cover-pdfs, cover-pdfs-forget: SearchOptions::provingBudget (nothing: the complete
    /// algorithm, every cell left proved unreachable).
    std::optional<std::uint64_t> provingBudget;
    /// Live counters for a progress line (SearchOptions::progress, CellClosingOptions::progress), or null.
    SearchProgress* progress = nullptr;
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
    /// With spec.provingBudget: cells given up (result.givenUp) that the run did not visit; neither
    /// covered nor proved unreachable.
    std::uint64_t unproved = 0;
};

/// Checks @p spec against @p map: start and goals inside the map and on passable cells, goals
/// present exactly for find-goal algorithms, no goal twice.
/// @throws InputError naming the option, the coordinates and, for blocked cells, the character.
void validate(const GridRunSpec& spec, const MovingAiMap& map);

/// Validates, then runs the algorithm with a GridSensor on the map's true grid.
GridRunReport runGrid(const MovingAiMap& map, const GridRunSpec& spec);

/// The marks of every cell, frame by frame, of a run made with `spec.logMoves` (for the viewer's
/// hover). Frame k (1-based) is the agent on trajectory entry k - 1 after every attempt it made
/// there: the marks by which it chose the move it then made. They are the marks of a
/// from-scratch breadth-first sweep (referenceMarks) over the knowledge the run's attempts give
/// at that frame, with the run's mark policy and goals (the retired ones gone); the incremental
/// and focused markers read the same values (the oracle tests check it on every read).
struct GridMarkFrames {
    /// frames[k - 1]: the cells whose mark at frame k differs from frame k - 1 (at frame 1: every
    /// marked cell), as (cell id, mark), kUnmarked for a mark lost.
    std::vector<std::vector<std::pair<VertexId, Mark>>> frames;
    /// Empty when frames are given; otherwise why not (the algorithm keeps no marks, no attempt
    /// log, or more than the budget of work).
    std::string unavailable;
};

/// GridMarkFrames of @p report on @p map, within @p maxCellFrames (frames x cells swept, and
/// changes kept): beyond it, or for dfs and cell-closing (no marks), `unavailable` says why.
/// @throws std::logic_error when the attempts do not make the trajectory (a bug).
GridMarkFrames marksByFrame(const MovingAiMap& map, const GridRunReport& report, std::uint64_t maxCellFrames);

}  // namespace sensorplan
