// Figs. 7-10, 7-11, 7-12, 7-15, 7-16: OSP vs P-DFS find-goal on one kind of grid world.
#include "Comparison.h"
#include "ExperimentList.h"
#include "ProblemText.h"
#include "Trials.h"

namespace sensorplan::eval::detail {

FigureResult findGoalFigure(const RunConfig& config, const std::string& id, const GridWorldSpec& spec) {
    const auto t0 = Clock::now();
    const FigureInfo& info = *findFigure(id);
    const std::size_t n = trialsOf(info, config);
    const auto outcomes = runTrials<PairOutcome>(id, n, config, [&](std::size_t i) {
        Rng rng = Rng::forTrial(config.seed, "find-" + id, i);
        const GridFindProblem p = randomFindProblem(spec, rng);
        return ospVsPdfs(p);
    });
    const Comparison c{id, info.thesisValue(), "OSP", "P-DFS", findText(spec), Normalise::ByA};
    FigureResult r{info, comparisonRows(c, outcomes), {}, 0};
    r.pictures.push_back(scatterPicture(info, c, outcomes, r.rows, config.seed));
    r.seconds = since(t0);
    return r;
}

}  // namespace sensorplan::eval::detail
