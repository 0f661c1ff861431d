#include "Trials.h"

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

double since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace sensorplan::eval::detail
