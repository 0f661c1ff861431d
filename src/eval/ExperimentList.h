#pragma once
// Private to sensorplan_eval: the experiment families, one file each. Each returns the results of
// every figure it makes; runFigures (Experiments.cpp) keeps the ones asked for.
#include <string>
#include <vector>

#include "sensorplan/eval/Experiments.h"
#include "sensorplan/eval/GridWorlds.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/Problem.h"

namespace sensorplan::eval::detail {

/// Figs. 7-1, 7-2: marks made by scratch and incremental marking, OSP and P-DFS, five sizes
/// (MarkingExperiment.cpp).
std::vector<FigureResult> markingExperiment(const RunConfig& config);

/// Figs. 7-3, 7-4: P-DFS and OSP against DFS without pruning, same problems (DfsExperiment.cpp).
std::vector<FigureResult> dfsExperiment(const RunConfig& config);

/// Figs. 7-6 .. 7-9: single explorations where one algorithm clearly beats the other, ch. 7.4.1
/// (ExampleExperiment.cpp).
std::vector<FigureResult> examplesExperiment(const RunConfig& config);

/// A guessed setting of a figure changed: the worlds of @p spec instead of the figure's.
struct WorldSensitivity {
    std::string setting;  ///< e.g. "f ~ U[0, 0.1]"
    GridWorldSpec spec;
};

/// OSP vs P-DFS find-goal on the worlds of @p spec: figs. 7-10, 7-11, 7-12, 7-15, 7-16
/// (FindGoalExperiment.cpp); then, per entry of @p sensitivities, the headline on as many
/// problems drawn from its spec (a sensitivity row).
FigureResult findGoalFigure(const RunConfig& config, const std::string& id, const GridWorldSpec& spec,
                            const std::vector<WorldSensitivity>& sensitivities = {});

/// Fig. 7-17: the OSP - P-DFS difference against the density of feasible paths (DensityExperiment.cpp).
std::vector<FigureResult> densityExperiment(const RunConfig& config);

/// Figs. 7-18 .. 7-21: coverage of @p side x @p side grids by OSP and @p bAlgorithm (P-DFS, or P-DFS
/// forgetting its tree at each goal) (CoverageExperiment.cpp).
FigureResult coverageFigure(const RunConfig& config, const std::string& id, int side, Algorithm bAlgorithm);

/// Figs. 7-22 (find-goal), 7-23 (cover-goal): the 2-link arm on its sheet graph among random discs
/// (ArmExperiment.cpp).
std::vector<FigureResult> armExperiment(const RunConfig& config, ProblemKind kind);

}  // namespace sensorplan::eval::detail
