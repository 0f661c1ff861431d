#include "Trials.h"

#include <cmath>

#include "sensorplan/search/Sensor.h"

namespace sensorplan::eval::detail {

std::size_t trialsOf(const FigureInfo& info, const RunConfig& config) {
    return config.trials ? *config.trials : info.trials;
}

SearchResult searchGrid(Algorithm algorithm, const GridGraph& grid, const Problem& problem,
                        const SearchOptions& options) {
    GridSensor sensor(grid);
    return runSearch(algorithm, grid, sensor, problem, options);
}

SearchResult searchGrid(Algorithm algorithm, const GridGraph& grid, const Problem& problem, MarkingKind marking) {
    SearchOptions options;
    options.marking = marking;
    return searchGrid(algorithm, grid, problem, options);
}

Problem findGoalProblem(VertexId start, VertexId goal) {
    GoalSet goals;
    goals.addGoal(goal);
    return Problem::findGoal(start, goals);
}

GridWorldSpec square(int side, ObstacleKind kind) {
    GridWorldSpec s;
    s.width = s.height = side;
    s.obstacles = kind;
    return s;
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double standardErrorOfMean(const std::vector<double>& v) {
    const std::size_t n = v.size();
    if (n < 2) return 0.0;
    const double m = mean(v);
    double ss = 0;
    for (double x : v) ss += (x - m) * (x - m);
    return std::sqrt(ss / static_cast<double>(n - 1) / static_cast<double>(n));
}

double ratioStandardError(const std::vector<double>& num, const std::vector<double>& den) {
    const double mn = mean(num), md = mean(den);
    if (md <= 0 || num.size() != den.size()) return 0.0;
    std::vector<double> residual;
    residual.reserve(num.size());
    for (std::size_t i = 0; i < num.size(); ++i) residual.push_back(num[i] - mn / md * den[i]);
    return standardErrorOfMean(residual) / md;
}

double since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace sensorplan::eval::detail
