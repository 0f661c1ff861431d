// Figs. 7-18 .. 7-21: coverage (every cell a goal, ch. 7.4.5), OSP vs P-DFS; in fig. 7-21 P-DFS
// forgets its tree at each goal.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "Comparison.h"
#include "ExperimentList.h"
#include "ProblemText.h"
#include "RandomOrderGrid.h"
#include "Trials.h"
#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan::eval::detail {

namespace {

/// One cover-goal problem: OSP against @p bAlgorithm, and (only for P-DFS-forget) OSP against
/// plain P-DFS for the reference row; OSP against @p bAlgorithm with random tie-breaks (a
/// sensitivity row); and, for P-DFS (figs. 7-18 .. 7-20), the coverage-gap candidates of issue 31
/// on the same problems: the cleaning moves only, the start moved to a corner, and random
/// tie-breaks with cleaning moves together.
struct CoverOutcome {
    PairOutcome forget, plain, shuffled;
    PairOutcome cleaning, corner, shuffledCleaning;
};

/// @p a and @p b's cleaning moves (until the last reachable cell was first entered) as their moves.
PairOutcome cleaningOutcome(const SearchResult& a, const SearchResult& b) {
    PairOutcome o;
    o.a = static_cast<double>(a.cleaningMoves);
    o.b = static_cast<double>(b.cleaningMoves);
    return o;
}

/// OSP against @p bAlgorithm on @p p (the density and obstacle-model sensitivity rows).
PairOutcome coverPair(const GridCoverProblem& p, Algorithm bAlgorithm) {
    const Problem problem = Problem::coverGoal(p.world.grid, p.start);
    return pairOutcome(searchGrid(Algorithm::Osp, p.world.grid, problem),
                       searchGrid(bAlgorithm, p.world.grid, problem));
}

CoverOutcome coverTrial(const GridCoverProblem& p, Algorithm bAlgorithm, Rng& rng) {
    const Problem problem = Problem::coverGoal(p.world.grid, p.start);
    const std::vector<char> reach = reachableCells(p.world.grid, p.start);
    const auto reachable = static_cast<std::uint64_t>(std::count(reach.begin(), reach.end(), 1));
    const SearchResult osp = searchGrid(Algorithm::Osp, p.world.grid, problem);
    const SearchResult b = searchGrid(bAlgorithm, p.world.grid, problem);
    CoverOutcome o;
    o.forget = pairOutcome(osp, b);
    o.forget.incomplete = osp.covered != reachable || b.covered != reachable;
    o.forget.extra = static_cast<double>(reachable);  // the cells to cover, start included
    if (bAlgorithm == Algorithm::PdfsForget) {
        const SearchResult plain = searchGrid(Algorithm::Pdfs, p.world.grid, problem);
        o.plain = pairOutcome(osp, plain);
        o.plain.incomplete = osp.covered != reachable || plain.covered != reachable;
    }
    const RandomOrderGrid shuffled(p.world.grid, rng);
    GridSensor sensor(p.world.grid);
    const SearchResult ospR = runSearch(Algorithm::Osp, shuffled, sensor, problem);
    const SearchResult bR = runSearch(bAlgorithm, shuffled, sensor, problem);
    o.shuffled = pairOutcome(ospR, bR);
    o.shuffled.incomplete = ospR.covered != reachable || bR.covered != reachable;
    if (bAlgorithm == Algorithm::Pdfs) {
        o.cleaning = cleaningOutcome(osp, b);
        o.shuffledCleaning = cleaningOutcome(ospR, bR);
        GridCoverProblem corner = p;
        corner.start = 0;  // cell (0, 0): small obstacles block no cell
        o.corner = coverPair(corner, bAlgorithm);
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
    row.role = RowRole::Detail;  // another comparison, not a reading of the figure's
    return row;
}

}  // namespace

const char* const kRandomOrderText =
    "the figure's problems; ties between equally marked neighbours broken at random: each vertex lists its "
    "neighbours in one of the 24 orders, drawn per vertex (the headline: graph order x + 1, y + 1, x - 1, y - 1, "
    "i.e. east, south, west, north with north = y - 1)";

/// The outcomes gapRows reads: the headline's, and the same problems measured the other ways.
struct GapOutcomes {
    const std::vector<PairOutcome>&headline, &cleaning, &corner, &shuffledCleaning;
};

/// The coverage-gap candidates of issue 31 that need no new worlds (docs/RESULTS.md, "The coverage
/// gap"): what counts as a coverage move (cleaning moves only), the normalisation (by P-DFS), the
/// start (a corner), and the readings most favourable to the thesis's value together.
void gapRows(const Comparison& c, std::vector<ResultRow>& rows, const GapOutcomes& o, const std::string& command) {
    Comparison byB = c;
    byB.normalise = Normalise::SavingByB;
    const auto add = [&](const Comparison& k, const std::vector<PairOutcome>& outcomes, const std::string& setting,
                         const std::string& problems, RowRole role) {
        ResultRow row = sensitivityRow(k, outcomes, setting, problems + command);
        if (role == RowRole::Alternative) {
            row.quantity = "coverage-gap candidate, " + row.quantity.substr(std::string("sensitivity, ").size());
            row.role = role;
        }
        rows.push_back(std::move(row));
    };
    const std::string cleaning =
        "cleaning moves only: each run's moves until it first entered the last reachable cell (the moves after it "
        "go to proving the cells left over unreachable, which a robot that knew the reachable set would skip)";
    add(c, o.cleaning, "cleaning moves only", "the figure's problems and runs; " + cleaning + ".",
        RowRole::Alternative);
    add(byB, o.headline, "normalised by P-DFS",
        "the figure's problems and moves; (P-DFS - OSP) / P-DFS, the share of P-DFS's moves OSP saves, instead of "
        "(P-DFS - OSP) / OSP.",
        RowRole::Alternative);
    // The optimum: a coverage run needs at least (reachable cells - 1) moves, P-DFS at most 2 (N - 1)
    // (every tree edge twice, ch. 5.5 (e)). How far each algorithm is from those bounds says which
    // of them would have to differ for the thesis's gap.
    std::vector<double> least, ospMoves, pdfsMoves, gap;
    for (const PairOutcome& x : o.headline) {
        least.push_back(std::max(0.0, x.extra - 1.0));
        ospMoves.push_back(x.a);
        pdfsMoves.push_back(x.b);
        gap.push_back(x.b - x.a);
    }
    const std::string optimum =
        "the figure's problems and moves; the optimum (a lower bound) is N - 1 moves for N reachable cells, start "
        "included (a path entering each cell once); ";
    for (const auto& [name, moves] :
         {std::pair<std::string, const std::vector<double>*>{c.nameA, &ospMoves}, {c.nameB, &pdfsMoves}})
        rows.push_back(
            {c.figure, "coverage-gap evidence: mean " + name + " moves / mean (reachable cells - 1)", "",
             mean(least) > 0 ? mean(*moves) / mean(least) : 0.0, "", o.headline.size(),
             optimum + "ratio of the means (P-DFS is bounded by 2x, every tree edge walked twice)." + command,
             ratioStandardError(*moves, least), RowRole::Detail});
    rows.push_back({c.figure,
                    "coverage-gap candidate, normalised by the optimum: (P-DFS - OSP) / (reachable cells - 1)",
                    c.thesis, mean(least) > 0 ? 100.0 * mean(gap) / mean(least) : 0.0, "%", o.headline.size(),
                    optimum + "(mean P-DFS moves - mean OSP moves) / mean (N - 1)." + command,
                    100.0 * ratioStandardError(gap, least), RowRole::Alternative});
    add(c, o.corner, "start in a corner",
        "the figure's worlds, the start moved to cell (0, 0) (the thesis does not say where its coverage runs "
        "start; the headline draws the start uniformly).",
        RowRole::Sensitivity);
    add(c, o.shuffledCleaning, "random tie-break order, cleaning moves only",
        std::string(kRandomOrderText) + "; and " + cleaning + ".", RowRole::Sensitivity);
    add(byB, o.shuffledCleaning, "random tie-break order, cleaning moves only, normalised by P-DFS",
        "the row above normalised by P-DFS's moves: every reading here that lowers the gap, together.",
        RowRole::Sensitivity);
}

/// Figs. 7-18 .. 7-20's guessed world settings, as the find-goal figures vary them: the range of f
/// (sparser, and denser than our U[0, 0.4]) and the obstacle model (fig. 7-16's big obstacles, and
/// walls).
std::vector<WorldSensitivity> coverWorldSensitivities(int side) {
    std::vector<WorldSensitivity> out;
    for (double top : {0.1, 0.2, 0.6}) {
        GridWorldSpec s = square(side);
        s.maxClosedFraction = top;
        out.push_back({"f ~ U[0, " + formatFixed(top, 1) + "]", s});
    }
    out.push_back({"big obstacles (blocked rectangles of 2..4 x 2..4 cells, as fig. 7-16)",
                   square(side, ObstacleKind::BlockedClusters)});
    out.push_back({"walls of 2..4 cut edges", square(side, ObstacleKind::CutWalls)});
    return out;
}

FigureResult coverageFigure(const RunConfig& config, const std::string& id, int side, Algorithm bAlgorithm) {
    const auto t0 = Clock::now();
    const FigureInfo& info = *findFigure(id);
    const std::size_t n = trialsOf(info, config);
    const GridWorldSpec spec = square(side);
    const bool forget = bAlgorithm == Algorithm::PdfsForget;
    const auto outcomes = runTrials<CoverOutcome>(id, n, config, [&](std::size_t i) {
        Rng rng = Rng::forTrial(config.seed, "cover-" + id, i);
        const GridCoverProblem problem = randomCoverProblem(spec, rng);
        return coverTrial(problem, bAlgorithm, rng);
    });
    std::vector<PairOutcome> pairs, plain, shuffled, cleaning, corner, shuffledCleaning;
    for (const CoverOutcome& o : outcomes) {
        pairs.push_back(o.forget);
        plain.push_back(o.plain);
        shuffled.push_back(o.shuffled);
        cleaning.push_back(o.cleaning);
        corner.push_back(o.corner);
        shuffledCleaning.push_back(o.shuffledCleaning);
    }
    const std::string nameB = forget ? "P-DFS-forget" : "P-DFS";
    const std::string problems =
        coverText(spec) + (forget ? ". P-DFS-forget: P-DFS that forgets its visited tree (restarts the tree at the "
                                    "current vertex) each time it reaches a goal"
                                  : "");
    const Comparison c{id, info.thesisValue(), "OSP", nameB, problems, Normalise::ByA, ExtraRow::IncompleteRuns};
    FigureResult r{info, comparisonRows(c, pairs), {}, 0};
    if (forget) r.rows.push_back(referenceRow(id, plain));
    r.rows.push_back(sensitivityRow(c, shuffled, "random tie-break order", kRandomOrderText));
    if (!forget) {
        const std::string command = " Command: sensorplan reproduce --figure " + id + ".";
        for (const WorldSensitivity& s : coverWorldSensitivities(side)) {
            const auto drawn = runTrials<PairOutcome>(id, n, config, [&](std::size_t i) {
                Rng rng = Rng::forTrial(config.seed, "cover-" + id + " " + s.setting, i);
                return coverPair(randomCoverProblem(s.spec, rng), bAlgorithm);
            });
            r.rows.push_back(sensitivityRow(c, drawn, s.setting, coverText(s.spec) + "." + command));
        }
        gapRows(c, r.rows, GapOutcomes{pairs, cleaning, corner, shuffledCleaning}, command);
    }
    r.pictures.push_back(scatterPicture(info, c, pairs, r.rows, config.seed));
    r.seconds = since(t0);
    return r;
}

}  // namespace sensorplan::eval::detail
