// Figs. 7-10, 7-11, 7-12, 7-15, 7-16: OSP vs P-DFS find-goal on one kind of grid world.
#include "Comparison.h"
#include "ExperimentList.h"
#include "ProblemText.h"
#include "Trials.h"

namespace sensorplan::eval::detail {

FigureResult findGoalFigure(const RunConfig& config, const std::string& id, const GridWorldSpec& spec,
                            const std::vector<WorldSensitivity>& sensitivities) {
    const auto t0 = Clock::now();
    const FigureInfo& info = *findFigure(id);
    const std::size_t n = trialsOf(info, config);
    const auto draw = [&](const GridWorldSpec& worlds, const std::string& stream) {
        return runTrials<PairOutcome>(id, n, config, [&](std::size_t i) {
            Rng rng = Rng::forTrial(config.seed, stream, i);
            return ospVsPdfs(randomFindProblem(worlds, rng));
        });
    };
    const auto outcomes = draw(spec, "find-" + id);
    const Comparison c{id, info.thesisValue(), "OSP", "P-DFS", findText(spec), Normalise::ByA};
    FigureResult r{info, comparisonRows(c, outcomes), {}, 0};
    for (const WorldSensitivity& s : sensitivities)
        r.rows.push_back(sensitivityRow(c, draw(s.spec, "find-" + id + " " + s.setting), s.setting, findText(s.spec)));
    r.pictures.push_back(scatterPicture(info, c, outcomes, r.rows, config.seed));
    r.seconds = since(t0);
    return r;
}

}  // namespace sensorplan::eval::detail
