#pragma once
/// @file The --memory budget of grid, plan and cover: a run's peak memory estimated before it
/// starts, from the input's size and what was measured per cell and per vertex, and the run refused
/// up front (exit 2, the estimate and the budget) when it would not fit, rather than dying at 7 GB.
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "sensorplan/runs/GridRun.h"

namespace sensorplan::cli {

/// The default budget, MiB: the machine's physical memory, at most 4096 MiB (so that no run the
/// tool accepts by default exceeds 4 GB, on any machine).
std::uint64_t defaultMemoryMiB();

/// Declares `--memory MiB` on @p sub, defaulting @p mib to defaultMemoryMiB().
void addMemoryOption(CLI::App& sub, std::uint64_t& mib);

/// The estimated peak resident memory (bytes) of `grid --algorithm @p algorithm` on a map of
/// @p cells cells: what the map, the agent's knowledge and marks and the run's record take; more
/// when @p attempts are kept (--log-moves, --picture, --viewer), with @p json (the trajectory as
/// JSON), and with @p jsonAttempts (--json --log-moves: every attempt as JSON).
std::uint64_t estimateGridRunBytes(GridAlgorithm algorithm, std::uint64_t cells, bool json, bool attempts,
                                   bool jsonAttempts);

/// The estimated peak resident memory (bytes) of plan or cover on a scene of @p vertices graph
/// vertices and @p taskCells task cells (@p cover: one goal group per cell; @p json: the trajectory
/// printed as JSON).
std::uint64_t estimateSceneRunBytes(std::uint64_t vertices, std::uint64_t taskCells, bool cover, bool json);

/// @throws InputError "--memory MIB: RUN would need about N MiB, more than the budget; ..." when
///         @p estimateBytes exceeds @p budgetMiB.
void requireWithinMemory(const std::string& run, std::uint64_t estimateBytes, std::uint64_t budgetMiB);

}  // namespace sensorplan::cli
