// Figs. 7-18 .. 7-21: coverage (every cell a goal, ch. 7.4.5), OSP vs P-DFS; in fig. 7-21 P-DFS
// forgets its tree at each goal.
#include <algorithm>
#include <cstdint>

#include "Comparison.h"
#include "ExperimentList.h"
#include "ProblemText.h"
#include "Trials.h"

namespace sensorplan::eval::detail {

namespace {

/// One cover-goal problem: OSP against @p bAlgorithm, and (only for P-DFS-forget) OSP against
/// plain P-DFS for the reference row.
struct CoverOutcome {
    PairOutcome forget, plain;
};

CoverOutcome coverTrial(const GridCoverProblem& p, Algorithm bAlgorithm) {
    const Problem problem = Problem::coverGoal(p.world.grid, p.start);
    const std::vector<char> reach = reachableCells(p.world.grid, p.start);
    const auto reachable = static_cast<std::uint64_t>(std::count(reach.begin(), reach.end(), 1));
    const SearchResult osp = searchGrid(Algorithm::Osp, p.world.grid, problem);
    const SearchResult b = searchGrid(bAlgorithm, p.world.grid, problem);
    CoverOutcome o;
    o.forget = pairOutcome(osp, b);
    o.forget.incomplete = osp.covered != reachable || b.covered != reachable;
    if (bAlgorithm == Algorithm::PdfsForget) {
        const SearchResult plain = searchGrid(Algorithm::Pdfs, p.world.grid, problem);
        o.plain = pairOutcome(osp, plain);
        o.plain.incomplete = osp.covered != reachable || plain.covered != reachable;
    }
    return o;
}

/// Fig. 7-21's reference row: plain P-DFS against OSP on the same problems.
ResultRow referenceRow(const std::string& id, const std::vector<PairOutcome>& plain) {
    const Comparison ref{id,
                         "",
                         "OSP",
                         "P-DFS",
                         "same problems, P-DFS keeping its tree (as figs. 7-18 .. 7-20)",
                         Normalise::ByA,
                         ExtraRow::None};
    ResultRow row = comparisonRows(ref, plain)[0];
    row.quantity = "reference: moves, P-DFS (keeping its tree) vs OSP, same problems";
    return row;
}

}  // namespace

FigureResult coverageFigure(const RunConfig& config, const std::string& id, int side, Algorithm bAlgorithm) {
    const auto t0 = Clock::now();
    const FigureInfo& info = *findFigure(id);
    const std::size_t n = trialsOf(info, config);
    const GridWorldSpec spec = square(side);
    const bool forget = bAlgorithm == Algorithm::PdfsForget;
    const auto outcomes = runTrials<CoverOutcome>(id, n, config, [&](std::size_t i) {
        Rng rng = Rng::forTrial(config.seed, "cover-" + id, i);
        return coverTrial(randomCoverProblem(spec, rng), bAlgorithm);
    });
    std::vector<PairOutcome> pairs, plain;
    for (const CoverOutcome& o : outcomes) {
        pairs.push_back(o.forget);
        plain.push_back(o.plain);
    }
    const std::string nameB = forget ? "P-DFS-forget" : "P-DFS";
    const std::string problems =
        coverText(spec) + (forget ? ". P-DFS-forget: P-DFS that forgets its visited tree (restarts the tree at the "
                                    "current vertex) each time it reaches a goal"
                                  : "");
    const Comparison c{id, info.thesisValue(), "OSP", nameB, problems, Normalise::ByA, ExtraRow::IncompleteRuns};
    FigureResult r{info, comparisonRows(c, pairs), {}, 0};
    if (forget) r.rows.push_back(referenceRow(id, plain));
    r.pictures.push_back(scatterPicture(info, c, pairs, r.rows, config.seed));
    r.seconds = since(t0);
    return r;
}

}  // namespace sensorplan::eval::detail
