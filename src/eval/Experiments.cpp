// runFigures: which experiment makes which figures, and running the ones asked for. The
// experiments are in one file per family (ExperimentList.h); the figures and the thesis's values
// in Figures.cpp.
#include "sensorplan/eval/Experiments.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "ExperimentList.h"
#include "Trials.h"

namespace sensorplan::eval {

namespace {

using detail::square;
using detail::WorldSensitivity;

/// Figs. 7-10 .. 7-12's guessed setting: the range of the closed fraction f ("various densities").
std::vector<WorldSensitivity> densityRanges(int side) {
    std::vector<WorldSensitivity> out;
    for (double top : {0.1, 0.2}) {
        GridWorldSpec s = square(side);
        s.maxClosedFraction = top;
        out.push_back({top == 0.1 ? "f ~ U[0, 0.1]" : "f ~ U[0, 0.2]", s});
    }
    return out;
}

/// Fig. 7-16's guessed setting: what "each obstacle cuts several edges" is (blocked rectangles in
/// the headline).
std::vector<WorldSensitivity> bigObstacleModels() {
    std::vector<WorldSensitivity> out;
    for (const auto& [lo, hi] : {std::pair<int, int>{2, 4}, std::pair<int, int>{5, 8}}) {
        GridWorldSpec s = square(20, ObstacleKind::CutWalls);
        s.minWallLength = lo;
        s.maxWallLength = hi;
        out.push_back({"walls of " + std::to_string(lo) + ".." + std::to_string(hi) + " cut edges", s});
    }
    return out;
}

using Experiment = std::vector<FigureResult> (*)(const RunConfig&);

struct ExperimentEntry {
    std::vector<std::string> figures;  ///< the figures it makes
    Experiment run;
};

const std::vector<ExperimentEntry>& experiments() {
    using C = const RunConfig&;
    static const std::vector<ExperimentEntry> all = {
        {{"7-1", "7-2"}, detail::markingExperiment},
        {{"7-3", "7-4"}, detail::dfsExperiment},
        {{"7-6", "7-7", "7-8", "7-9"}, detail::examplesExperiment},
        {{"7-10"},
         [](C c) -> std::vector<FigureResult> {
             return {detail::findGoalFigure(c, "7-10", square(10), densityRanges(10))};
         }},
        {{"7-11"},
         [](C c) -> std::vector<FigureResult> {
             return {detail::findGoalFigure(c, "7-11", square(20), densityRanges(20))};
         }},
        {{"7-12"},
         [](C c) -> std::vector<FigureResult> {
             return {detail::findGoalFigure(c, "7-12", square(30), densityRanges(30))};
         }},
        {{"7-15"},
         [](C c) -> std::vector<FigureResult> {
             return {detail::findGoalFigure(c, "7-15", square(20), densityRanges(20))};
         }},
        {{"7-16"},
         [](C c) -> std::vector<FigureResult> {
             return {detail::findGoalFigure(c, "7-16", square(20, ObstacleKind::BlockedClusters), bigObstacleModels())};
         }},
        {{"7-17"}, detail::densityExperiment},
        {{"7-18"},
         [](C c) -> std::vector<FigureResult> { return {detail::coverageFigure(c, "7-18", 10, Algorithm::Pdfs)}; }},
        {{"7-19"},
         [](C c) -> std::vector<FigureResult> { return {detail::coverageFigure(c, "7-19", 20, Algorithm::Pdfs)}; }},
        {{"7-20"},
         [](C c) -> std::vector<FigureResult> { return {detail::coverageFigure(c, "7-20", 30, Algorithm::Pdfs)}; }},
        {{"7-21"},
         [](C c) -> std::vector<FigureResult> {
             return {detail::coverageFigure(c, "7-21", 20, Algorithm::PdfsForget)};
         }},
        {{"7-22"}, [](C c) { return detail::armExperiment(c, ProblemKind::FindGoal); }},
        {{"7-23"}, [](C c) { return detail::armExperiment(c, ProblemKind::CoverGoal); }},
    };
    return all;
}

}  // namespace

std::vector<FigureResult> runFigures(const std::vector<std::string>& ids, const RunConfig& config) {
    for (const std::string& id : ids)
        if (!findFigure(id))
            throw std::invalid_argument("runFigures: unknown figure \"" + id + "\" (check findFigure)");
    if (config.trials && *config.trials == 0) throw std::invalid_argument("runFigures: trials must be >= 1");
    const auto wanted = [&](const std::string& id) {
        return ids.empty() || std::find(ids.begin(), ids.end(), id) != ids.end();
    };
    std::vector<FigureResult> out;
    for (const ExperimentEntry& e : experiments()) {
        if (std::none_of(e.figures.begin(), e.figures.end(), wanted)) continue;
        for (FigureResult& r : e.run(config))
            if (wanted(r.info.id)) out.push_back(std::move(r));
    }
    return out;
}

}  // namespace sensorplan::eval
