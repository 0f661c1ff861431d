// Figs. 7-3, 7-4: P-DFS and OSP against DFS without pruning (ch. 7.3), on the same problems.
#include <string>
#include <utility>
#include <vector>

#include "Comparison.h"
#include "ExperimentList.h"
#include "ProblemText.h"
#include "Trials.h"

namespace sensorplan::eval::detail {

std::vector<FigureResult> dfsExperiment(const RunConfig& config) {
    const auto t0 = Clock::now();
    const FigureInfo& f3 = *findFigure("7-3");
    const FigureInfo& f4 = *findFigure("7-4");
    const std::size_t n = trialsOf(f3, config);
    const GridWorldSpec spec;
    struct Outcome {
        PairOutcome pdfs, osp;  // a = P-DFS or OSP, b = DFS
    };
    /// n problems of @p worlds, each solved by P-DFS, OSP and DFS: (P-DFS vs DFS, OSP vs DFS).
    const auto draw = [&](const GridWorldSpec& worlds, const std::string& stream) {
        const auto outcomes = runTrials<Outcome>("7-3/7-4", n, config, [&](std::size_t i) {
            Rng rng = Rng::forTrial(config.seed, stream, i);
            const GridFindProblem p = randomFindProblem(worlds, rng);
            const Problem problem = findGoalProblem(p.start, p.goal);
            const SearchResult osp = searchGrid(Algorithm::Osp, p.world.grid, problem);
            const SearchResult pdfs = searchGrid(Algorithm::Pdfs, p.world.grid, problem);
            const SearchResult dfs = searchGrid(Algorithm::Dfs, p.world.grid, problem);
            Outcome o{pairOutcome(pdfs, dfs), pairOutcome(osp, dfs)};
            o.pdfs.rejected = o.osp.rejected = static_cast<double>(p.rejectedDraws);
            return o;
        });
        std::pair<std::vector<PairOutcome>, std::vector<PairOutcome>> out;
        for (const Outcome& o : outcomes) {
            out.first.push_back(o.pdfs);
            out.second.push_back(o.osp);
        }
        return out;
    };
    const auto [pdfs, osp] = draw(spec, "dfs");
    // Normalised by the better algorithm, as 7-10 .. 7-23 are ("P-DFS performs about 40% better than
    // DFS" read like "OSP performs about 5% better than P-DFS"); the share of DFS's moves saved is
    // the alternative row (docs/RESULTS.md, "What difference means here").
    const Comparison c3{"7-3",          f3.thesisValue(),        "P-DFS", "DFS", findText(spec),
                        Normalise::ByA, ExtraRow::DrawsRejected, true};
    const Comparison c4{"7-4",          f4.thesisValue(),        "OSP", "DFS", findText(spec),
                        Normalise::ByA, ExtraRow::DrawsRejected, true};
    FigureResult r3{f3, comparisonRows(c3, pdfs), {}, 0}, r4{f4, comparisonRows(c4, osp), {}, 0};
    // The thesis's "various densities" of cut edges, guessed as f ~ U[0, 0.4]: the same rows for
    // sparser worlds.
    for (const double top : {0.1, 0.2}) {
        GridWorldSpec sparse = spec;
        sparse.maxClosedFraction = top;
        const std::string setting = top == 0.1 ? "f ~ U[0, 0.1]" : "f ~ U[0, 0.2]";
        const auto [sparsePdfs, sparseOsp] = draw(sparse, "dfs " + setting);
        r3.rows.push_back(sensitivityRow(c3, sparsePdfs, setting, findText(sparse)));
        r4.rows.push_back(sensitivityRow(c4, sparseOsp, setting, findText(sparse)));
    }
    r3.pictures.push_back(scatterPicture(f3, c3, pdfs, r3.rows, config.seed));
    r4.pictures.push_back(scatterPicture(f4, c4, osp, r4.rows, config.seed));
    r3.seconds = r4.seconds = since(t0) / 2;
    return {r3, r4};
}

}  // namespace sensorplan::eval::detail
