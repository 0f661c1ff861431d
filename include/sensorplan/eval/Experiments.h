#pragma once
/// @file The thesis's chapter 7 experiments, one per figure, behind `sensorplan reproduce`.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sensorplan/eval/ResultRow.h"
#include "sensorplan/eval/Shards.h"

namespace sensorplan::eval {

/// Called after each finished trial (from worker threads, one call at a time).
using ProgressFn = std::function<void(const std::string& figure, std::size_t done, std::size_t total)>;

struct RunConfig {
    /// Trials per problem set, overriding every figure's own count (the thesis's: 750 or 1000); >= 1.
    std::optional<std::size_t> trials;
    std::uint64_t seed = 1;  ///< same seed, same numbers (whatever the thread count)
    unsigned threads = 0;    ///< worker threads; 0 = std::thread::hardware_concurrency()
    ProgressFn progress;     ///< optional
    /// Run only this slice of every problem set's trials (`reproduce --shard K/N`); the rows of a
    /// sharded run are not the sweep's: its ledger is (writeShard).
    Shard shard;
    /// Optional, not owned. Recording: every problem set's outcomes of the shard go into it.
    /// Replaying (mergeShards): the outcomes come from it and no trial runs.
    TrialLedger* ledger = nullptr;
};

/// A value the thesis states for a figure, as it states it.
struct ThesisValue {
    std::string quantity;  ///< which of the figure's numbers: empty = the headline, else e.g. "100 vertices"
    std::string text;      ///< "5.23%", "~20x", "> 0 (P-DFS gains at low density)"
    /// Where the value is drawn in the figure's plot (x, y), when it is (fig. 7-1's reference points).
    std::optional<std::array<double, 2>> point;
};

/// A figure the engine can reproduce.
struct FigureInfo {
    std::string id;                     ///< "7-1" ... "7-23"
    std::string title;                  ///< the thesis's caption, shortened
    std::size_t trials = 0;             ///< the thesis's trial count per problem set
    std::string setup;                  ///< the problems, in one sentence
    std::vector<ThesisValue> thesis{};  ///< what the thesis reports for it; empty for the single explorations

    /// The text of the thesis value for @p quantity (empty = the headline); "" when it gives none.
    const std::string& thesisValue(const std::string& quantity = "") const;
};

/// Every figure, in thesis order: 7-1, 7-2, 7-3, 7-4, 7-6, 7-7, 7-8, 7-9 (single explorations),
/// 7-10, 7-11, 7-12, 7-15, 7-16, 7-17, 7-18, 7-19, 7-20, 7-21, 7-22, 7-23, with the thesis's values:
/// the one table of what the thesis reports.
const std::vector<FigureInfo>& figureCatalogue();
/// The figure with this id, or nullptr.
const FigureInfo* findFigure(const std::string& id);

/// A picture a figure can draw: a plot, or a single exploration (figs. 7-6 .. 7-9, arm examples).
struct FigurePicture {
    std::string name;                                   ///< file stem, e.g. "fig7-11" or "fig7-17-scatter"
    std::function<void(const std::string& path)> draw;  ///< writes PNG or SVG by the extension
};

/// What one figure's experiment produced.
struct FigureResult {
    FigureInfo info;
    std::vector<ResultRow> rows;
    std::vector<FigurePicture> pictures;
    double seconds = 0.0;  ///< wall-clock time of the experiment (a shared run is split evenly)
};

/// Runs the experiments behind @p ids (in catalogue order, each once; figures that share a
/// problem set, 7-1/7-2 and 7-3/7-4, share one run). Trials run in parallel; each trial draws
/// from its own seeded stream (Rng::forTrial), so the numbers depend only on the seed and the
/// trial count. An empty @p ids means every figure.
/// @pre every id is findFigure()'s (the CLI names an unknown --figure itself)
/// @throws std::invalid_argument for an unknown id or trials == 0.
std::vector<FigureResult> runFigures(const std::vector<std::string>& ids, const RunConfig& config);

}  // namespace sensorplan::eval
