#include "MemoryBudget.h"

#include <algorithm>

#include <unistd.h>

#include "sensorplan/core/Error.h"

namespace sensorplan::cli {

namespace {

constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;
constexpr std::uint64_t kDefaultCapMiB = 4096;

/// What a grid run takes per map cell (bytes): the peak resident memory measured on maps with 20%
/// of the cells blocked at random, 1024^2 to 8192^2 (docs/PERFORMANCE.md, "Memory per cell"), less
/// the program's own 20 MB, with a third or more added and rounded up. Since issue 25 (step 12) the
/// trajectory is 4 bytes a move, the knowledge 4 bytes a cell, the goals of a coverage run bits, and
/// the JSON is written as it is read, so --json costs next to nothing; the attempts (--log-moves,
/// --picture, --viewer) are still 24 bytes each in a doubling vector.
struct GridCost {
    std::uint64_t perCell;       ///< the map, the graph, the knowledge, the marks, the agent's state
    std::uint64_t attempts;      ///< more when the attempts are kept (--log-moves, --picture, --viewer)
    std::uint64_t json;          ///< more with --json: the trajectory as JSON
    std::uint64_t jsonAttempts;  ///< more with --json --log-moves: every attempt as JSON
};

GridCost gridCost(GridAlgorithm algorithm) {
    // Measured peaks less the program (bytes per cell): cover-pdfs 18.4 (2048^2), 18.6 (4096^2),
    // 18.7 (8192^2); cover-osp 15.8, 15.9; +0 with --json; cover-pdfs --log-moves +100 (1024^2).
    // cell-closing 22 at 1024^2, +0 --json, +191 --json --log-moves. The find-goal agents (the
    // focused marker, not reworked here) took 27 per cell at 1024^2 on a run over part of the
    // map: they keep a bound of their own.
    if (algorithm == GridAlgorithm::CellClosing) return {32, 300, 4, 0};
    if (isFindGoal(algorithm)) return {100, 150, 4, 0};
    return {28, 150, 4, 0};
}

/// The program itself (code, libraries, OMPL's and FCL's statics) before any input.
constexpr std::uint64_t kBaseBytes = 40 * kMiB;

}  // namespace

std::uint64_t defaultMemoryMiB() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGE_SIZE);
    if (pages <= 0 || pageSize <= 0) return kDefaultCapMiB;
    const std::uint64_t physical = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize) / kMiB;
    return std::min(physical, kDefaultCapMiB);
}

void addMemoryOption(CLI::App& sub, std::uint64_t& mib) {
    mib = defaultMemoryMiB();
    sub.add_option("--memory", mib,
                   "Memory budget, MiB (default: the machine's physical memory, at most 4096): a run whose "
                   "estimated peak exceeds it is refused before it starts, with the estimate")
        ->check(CLI::Range(std::uint64_t{64}, std::uint64_t{1} << 24));
}

std::uint64_t estimateGridRunBytes(GridAlgorithm algorithm, std::uint64_t cells, bool json, bool attempts,
                                   bool jsonAttempts) {
    const GridCost c = gridCost(algorithm);
    const std::uint64_t perCell =
        c.perCell + (attempts ? c.attempts : 0) + (json ? c.json : 0) + (json && jsonAttempts ? c.jsonAttempts : 0);
    return kBaseBytes + cells * perCell;
}

std::uint64_t estimateSceneRunBytes(std::uint64_t vertices, std::uint64_t taskCells, bool cover, bool json) {
    // Measured: a 2-link lattice of 2048^2 vertices loads and starts cover in 633 MB (140 B per
    // vertex), with a 4096^2 task grid in 1281 MB (39 B more per task cell). The run adds what a grid
    // agent keeps per vertex (up to 330 B), --json the trajectory (up to 400 B per vertex).
    const std::uint64_t perVertex = 500 + (json ? 400 : 0);
    return kBaseBytes + vertices * perVertex + taskCells * (cover ? 48 : 8);
}

void requireWithinMemory(const std::string& run, std::uint64_t estimateBytes, std::uint64_t budgetMiB) {
    const std::uint64_t needMiB = (estimateBytes + kMiB - 1) / kMiB;
    if (needMiB <= budgetMiB) return;
    throw InputError("--memory " + std::to_string(budgetMiB) + ": " + run + " would need about " +
                     std::to_string(needMiB) + " MiB (estimated before the run), more than the budget of " +
                     std::to_string(budgetMiB) + " MiB; give --memory " + std::to_string(needMiB) +
                     " or more if the machine has it, or a smaller input");
}

}  // namespace sensorplan::cli
