#pragma once
/// @file The thesis's chapter 7 experiments, one per figure, behind `sensorplan reproduce`.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sensorplan::eval {

/// One line of the results table: the thesis's value beside ours.
struct ResultRow {
    std::string figure;      ///< "7-11"
    std::string quantity;    ///< what is measured, e.g. "moves (PDFS - OSP) / OSP"
    std::string thesis;      ///< the thesis's value as it states it ("5.23%", "~20x"); empty when it gives none
    double measured = 0.0;   ///< in `unit`
    std::string unit;        ///< "%", "x", "moves", "marks", "problems", "" (a plain number)
    std::size_t trials = 0;  ///< problems behind the number
    std::string definition;  ///< how the number is computed, which problems count, what a move is
};

/// "5.12%", "23.4x", "123.4".
std::string formatMeasured(const ResultRow& row);

/// Called after each finished trial (from worker threads, one call at a time).
using ProgressFn = std::function<void(const std::string& figure, std::size_t done, std::size_t total)>;

struct RunConfig {
    /// Trials per problem set, overriding every figure's own count (the thesis's: 750 or 1000); >= 1.
    std::optional<std::size_t> trials;
    std::uint64_t seed = 1;  ///< same seed, same numbers (whatever the thread count)
    unsigned threads = 0;    ///< worker threads; 0 = std::thread::hardware_concurrency()
    ProgressFn progress;     ///< optional
};

/// A figure the engine can reproduce.
struct FigureInfo {
    std::string id;          ///< "7-1" ... "7-23"
    std::string title;       ///< the thesis's caption, shortened
    std::size_t trials = 0;  ///< the thesis's trial count per problem set
    std::string setup;       ///< the problems, in one sentence
};

/// Every figure, in thesis order: 7-1, 7-2, 7-3, 7-4, 7-6, 7-7, 7-8, 7-9 (single explorations),
/// 7-10, 7-11, 7-12, 7-15, 7-16, 7-17, 7-18, 7-19, 7-20, 7-21, 7-22, 7-23.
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
/// @throws sensorplan::InputError naming an unknown id; std::invalid_argument for trials == 0.
std::vector<FigureResult> runFigures(const std::vector<std::string>& ids, const RunConfig& config);

/// Runs @p count calls of @p work(index) on @p threads threads (0 = hardware concurrency),
/// reporting each finished index to @p progress (may be empty) as (done, count). An exception
/// in any call is rethrown after every thread has stopped.
void parallelFor(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& work,
                 const std::function<void(std::size_t done, std::size_t total)>& progress = {});

}  // namespace sensorplan::eval
