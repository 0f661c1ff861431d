#include "MemoryBudget.h"

#include <algorithm>

#include <unistd.h>

#include "sensorplan/core/Error.h"

namespace sensorplan::cli {

namespace {

constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;
constexpr std::uint64_t kDefaultCapMiB = 4096;

/// What a grid run takes per map cell (bytes): the peak resident memory measured on maps with 20%
/// of the cells blocked at random, 1024^2 and 2048^2 (docs/PERFORMANCE.md, "Memory per cell"), with
/// a third or more added and rounded up. The JSON of a long trajectory and of every attempt is most
/// of it, and its share per cell grows with the map (cell-closing with --json --log-moves: 2500 B
/// per cell on 1024^2, above 3000 on 2048^2), so these bound what was measured, not an average.
struct GridCost {
    std::uint64_t perCell;       ///< the map, the graph, the knowledge, the marks, the agent's state
    std::uint64_t attempts;      ///< more when the attempts are kept (--log-moves, --picture, --viewer)
    std::uint64_t json;          ///< more with --json: the trajectory as JSON
    std::uint64_t jsonAttempts;  ///< more with --json --log-moves: every attempt as JSON
};

GridCost gridCost(GridAlgorithm algorithm) {
    // Measured peaks (bytes per cell, 2048^2 / 1024^2): cover-osp 250, +0 --json, +900 --json
    // --log-moves; cover-pdfs 138, +77, +1290, +100 --log-moves; cell-closing 74, +555, +2500..3000,
    // +210 --log-moves. The find-goal agents may explore the whole map: they count as the cover ones.
    if (algorithm == GridAlgorithm::CellClosing) return {100, 300, 750, 3000};
    return {330, 150, 150, 1700};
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
