#pragma once
// Private to sensorplan_eval: what every experiment does with its trials -- run them in parallel,
// search a grid problem, count and time them.
#include <chrono>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include "sensorplan/eval/Experiments.h"
#include "sensorplan/eval/GridWorlds.h"
#include "sensorplan/eval/Parallel.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/Problem.h"

namespace sensorplan::eval::detail {

/// Runs @p n trials fn(i) -> T on the configured threads, reporting progress under @p label: the
/// configured shard's trials only (the others stay T{}), recorded in the configured ledger; or, when
/// the ledger replays a merge, none, the outcomes read back from it. Every experiment draws its
/// trials here, so this is where a sweep is split and joined.
template <class T, class Fn>
std::vector<T> runTrials(const std::string& label, std::size_t n, const RunConfig& config, Fn fn) {
    static_assert(std::is_trivially_copyable_v<T>, "a shard records a trial's outcome as its bytes");
    std::vector<T> out(n);
    if (config.ledger != nullptr && config.ledger->replaying()) {
        config.ledger->replay(label, n, sizeof(T), out.data());
        return out;
    }
    const Shard& shard = config.shard;
    parallelFor(
        shard.share(n), config.threads,
        [&](std::size_t k) {
            const std::size_t i = shard.index + k * shard.count;
            out[i] = fn(i);
        },
        [&](std::size_t done, std::size_t total) {
            if (config.progress) config.progress(label, done, total);
        });
    if (config.ledger != nullptr) config.ledger->record(label, n, sizeof(T), shard, out.data());
    return out;
}

/// The trial count of @p info: the configured override, else the thesis's.
std::size_t trialsOf(const FigureInfo& info, const RunConfig& config);

/// @p algorithm on @p grid with a GridSensor on the true grid.
SearchResult searchGrid(Algorithm algorithm, const GridGraph& grid, const Problem& problem,
                        const SearchOptions& options = {});
/// The same with marks kept the way @p marking says (fig. 7-1's scratch baseline).
SearchResult searchGrid(Algorithm algorithm, const GridGraph& grid, const Problem& problem, MarkingKind marking);

/// A find-goal problem with the one goal @p goal.
Problem findGoalProblem(VertexId start, VertexId goal);

/// A square grid world of @p side cells.
GridWorldSpec square(int side, ObstacleKind kind = ObstacleKind::CutEdges);

double mean(const std::vector<double>& v);
/// Standard error of mean(@p v): sample standard deviation / sqrt(n); 0 for fewer than 2 values.
double standardErrorOfMean(const std::vector<double>& v);
/// Delta-method standard error of mean(@p num) / mean(@p den) over paired samples: that of the mean
/// of the residuals num - R den (R the ratio), divided by mean(den); 0 when mean(den) is 0.
double ratioStandardError(const std::vector<double>& num, const std::vector<double>& den);

using Clock = std::chrono::steady_clock;
/// Seconds since @p t0.
double since(Clock::time_point t0);

}  // namespace sensorplan::eval::detail
