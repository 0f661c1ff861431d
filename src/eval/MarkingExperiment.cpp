// Figs. 7-1, 7-2: how many marks scratch and incremental marking make, OSP and P-DFS, five sizes.
#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ExperimentList.h"
#include "FigureStyle.h"
#include "ProblemText.h"
#include "Trials.h"

namespace sensorplan::eval::detail {

namespace {

const std::vector<int> kSides{10, 20, 30, 40, 60};
const char* const kNames[2] = {"OSP", "P-DFS"};

/// One problem, each algorithm with both markings.
struct MarkingOutcome {
    double marks[2][2] = {{0, 0}, {0, 0}};  // [algorithm: OSP, P-DFS][marking: scratch, incremental]
    /// P-DFS's scratch baseline re-marking after its failed moves too (the sensitivity row).
    double pdfsScratchEveryChange = 0;
    /// OSP's scratch baseline re-marking before every attempt, not only after a failed one (the
    /// sensitivity row of issue 31), and the headline baseline replayed the same way (a check).
    double ospScratchEveryAttempt = 0, ospScratchReplayed = 0;
    bool sameMoves = true;
};

/// OSP's from-scratch marks replayed from its attempts: OSP marks the BFS distance from the goal over
/// every edge not known closed (the free-space assumption), so a full sweep marks the goal's
/// component of the grid without the edges its failed attempts closed. The component changes only
/// when an attempt fails, so one BFS per failure gives both baselines: re-marking after failures
/// only (the headline's; equal to the scratch run's marks) and before every attempt.
void replayOspScratch(int side, VertexId goal, const std::vector<Attempt>& attempts, MarkingOutcome& o) {
    GridGraph known(side, side);
    std::vector<VertexId> queue, next;
    std::vector<char> seen(known.idBound());
    const auto sweep = [&] {
        std::fill(seen.begin(), seen.end(), 0);
        queue.assign(1, goal);
        seen[goal] = 1;
        for (std::size_t i = 0; i < queue.size(); ++i) {
            known.neighbors(queue[i], next);
            for (VertexId w : next)
                if (!seen[w] && !known.cut(queue[i], w)) {
                    seen[w] = 1;
                    queue.push_back(w);
                }
        }
        return static_cast<double>(queue.size());
    };
    double marks = sweep();
    o.ospScratchReplayed = marks;
    for (std::size_t i = 0; i < attempts.size(); ++i) {
        o.ospScratchEveryAttempt += marks;
        if (attempts[i].ok) continue;
        known.cutEdge(attempts[i].from, attempts[i].to);
        marks = sweep();
        if (i + 1 < attempts.size()) o.ospScratchReplayed += marks;
    }
}

/// n problems per size in kSides, size after size.
std::vector<MarkingOutcome> runMarkingTrials(std::size_t n, const RunConfig& config) {
    return runTrials<MarkingOutcome>("7-1/7-2", n * kSides.size(), config, [&](std::size_t i) {
        const int side = kSides[i / n];
        GridWorldSpec spec;
        spec.width = spec.height = side;
        Rng rng = Rng::forTrial(config.seed, "marking-" + std::to_string(side), i % n);
        const GridFindProblem p = randomFindProblem(spec, rng);
        MarkingOutcome o;
        const Algorithm algorithms[2] = {Algorithm::Osp, Algorithm::Pdfs};
        for (int a = 0; a < 2; ++a) {
            const SearchResult s =
                searchGrid(algorithms[a], p.world.grid, findGoalProblem(p.start, p.goal), MarkingKind::Scratch);
            const SearchResult r =
                searchGrid(algorithms[a], p.world.grid, findGoalProblem(p.start, p.goal), MarkingKind::Incremental);
            o.marks[a][0] = static_cast<double>(s.marks);
            o.marks[a][1] = static_cast<double>(r.marks);
            o.sameMoves = o.sameMoves && s.trajectory == r.trajectory && s.failedMoves == r.failedMoves;
        }
        SearchOptions logged;
        logged.marking = MarkingKind::Scratch;
        logged.logAttempts = true;
        const SearchResult osp = searchGrid(Algorithm::Osp, p.world.grid, findGoalProblem(p.start, p.goal), logged);
        replayOspScratch(side, p.goal, osp.attempts, o);
        SearchOptions everyChange;
        everyChange.marking = MarkingKind::Scratch;
        everyChange.scratchRemarkOnEveryChange = true;
        const SearchResult e = searchGrid(Algorithm::Pdfs, p.world.grid, findGoalProblem(p.start, p.goal), everyChange);
        o.pdfsScratchEveryChange = static_cast<double>(e.marks);
        return o;
    });
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    const std::size_t h = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h), v.end());
    const double upper = v[h];
    if (v.size() % 2 == 1) return upper;
    return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h)));
}

/// Per size and algorithm: the reduction factor (the mean of per-search factors scratch /
/// incremental, the thesis's "on-average factor"; and the ratio of the totals) and the mean
/// incremental marks, the plots' data.
struct MarkingSeries {
    std::vector<double> factor[2], totalsRatio[2], meanMarks[2];
};

const char* const kFactorDefinition =
    "mean over the searches of each search's factor (marks with from-scratch marking / marks with ch. 6 "
    "incremental repair), the thesis's \"on-average factor of improvement\"; from scratch = a full BFS marking "
    "whenever knowledge changed in a way the algorithm's marks depend on (OSP: after a failed move; P-DFS: after "
    "every successful move, not after a failed one, ch. 5.5 (b)); a mark = one assignment of a mark value, goals' "
    "zeros included. ";
const char* const kTotalsDefinition =
    "total marks with from-scratch marking / total marks with ch. 6 incremental repair over the same searches "
    "(the ratio of totals: large searches weigh more); same baseline as the headline. ";
const char* const kEveryAttemptDefinition =
    "mean of per-search factors as the headline, but OSP's scratch baseline re-marks before every attempt (a full "
    "BFS whatever changed), not only after a failed move, the one change its marks depend on; counted by replaying "
    "the run's attempts (one BFS of the goal's component per failure, times the attempts it serves). ";
const char* const kMedianDefinition =
    "median over the searches of each search's factor (scratch / incremental marks, the headline's baseline): the "
    "factor is heavy-tailed, so the median is the typical search's and the mean is pulled up by a few long ones. ";
const char* const kEveryChangeDefinition =
    "mean of per-search factors as the headline, but P-DFS's scratch baseline also re-marks after each failed "
    "move, which its marks cannot depend on (ch. 5.5 (b)): the baseline used before issue 12. ";

/// The rows of both figures, one size after the other; fills @p series.
MarkingSeries markingRows(const std::vector<MarkingOutcome>& outcomes, std::size_t n, FigureResult& r1,
                          FigureResult& r2) {
    GridWorldSpec base;
    const std::string problems = "Find-goal problems: " + findText(base, "square grid of the size named,");
    MarkingSeries series;
    double differing = 0, replayDiffers = 0;
    for (std::size_t s = 0; s < kSides.size(); ++s) {
        std::vector<double> scratch[2], incremental[2], factors[2], everyChange, everyAttempt;
        for (std::size_t k = 0; k < n; ++k) {
            const MarkingOutcome& o = outcomes[s * n + k];
            for (int a = 0; a < 2; ++a) {
                scratch[a].push_back(o.marks[a][0]);
                incremental[a].push_back(o.marks[a][1]);
                factors[a].push_back(o.marks[a][0] / std::max(1.0, o.marks[a][1]));
            }
            everyChange.push_back(o.pdfsScratchEveryChange / std::max(1.0, o.marks[1][1]));
            everyAttempt.push_back(o.ospScratchEveryAttempt / std::max(1.0, o.marks[0][1]));
            replayDiffers += o.ospScratchReplayed == o.marks[0][0] ? 0 : 1;
            differing += o.sameMoves ? 0 : 1;
        }
        const int vertices = kSides[s] * kSides[s];
        const std::string size = std::to_string(vertices) + " vertices";
        for (int a = 0; a < 2; ++a) {
            const std::string name = std::string(kNames[a]) + ", " + size;
            series.factor[a].push_back(mean(factors[a]));
            series.totalsRatio[a].push_back(mean(incremental[a]) > 0 ? mean(scratch[a]) / mean(incremental[a]) : 0.0);
            series.meanMarks[a].push_back(mean(incremental[a]));
            r1.rows.push_back({"7-1", "marking reduction factor, " + name, r1.info.thesisValue(size),
                               series.factor[a].back(), "x", n, kFactorDefinition + problems,
                               standardErrorOfMean(factors[a]), RowRole::Headline});
            r1.rows.push_back({"7-1", "marking reduction factor, ratio of totals, " + name, r1.info.thesisValue(size),
                               series.totalsRatio[a].back(), "x", n, kTotalsDefinition + problems,
                               ratioStandardError(scratch[a], incremental[a]), RowRole::Alternative});
        }
        r1.rows.push_back({"7-1",
                           "sensitivity, P-DFS scratch baseline re-marking after failed moves too: marking reduction "
                           "factor, P-DFS, " +
                               size,
                           r1.info.thesisValue(size), mean(everyChange), "x", n, kEveryChangeDefinition + problems,
                           standardErrorOfMean(everyChange), RowRole::Sensitivity});
        r1.rows.push_back({"7-1",
                           "sensitivity, OSP scratch baseline re-marking before every attempt: marking reduction "
                           "factor, OSP, " +
                               size,
                           r1.info.thesisValue(size), mean(everyAttempt), "x", n, kEveryAttemptDefinition + problems,
                           standardErrorOfMean(everyAttempt), RowRole::Sensitivity});
        for (int a = 0; a < 2; ++a)
            r1.rows.push_back(
                {"7-1",
                 "marking reduction factor, median of per-search factors, " + std::string(kNames[a]) + ", " + size,
                 r1.info.thesisValue(size), median(factors[a]), "x", n, kMedianDefinition + problems, std::nullopt,
                 RowRole::Alternative});
        r2.rows.push_back({"7-2", "marks P-DFS / OSP, " + size + " (incremental marking)", r2.info.thesisValue(),
                           series.meanMarks[1].back() / std::max(1e-9, series.meanMarks[0].back()), "x", n,
                           "mean marks of P-DFS / mean marks of OSP, both with ch. 6 incremental marking, same "
                           "problems as fig. 7-1",
                           ratioStandardError(incremental[1], incremental[0]), RowRole::Headline});
        for (int a = 0; a < 2; ++a)
            r2.rows.push_back({"7-2", std::string("mean marks, ") + kNames[a] + ", " + size, "",
                               series.meanMarks[a].back(), "marks", n, "incremental marking; marks per search",
                               standardErrorOfMean(incremental[a])});
    }
    r1.rows.push_back({"7-1", "runs where scratch and incremental marking moved differently", "", differing, "runs",
                       n * kSides.size(),
                       "trajectories (and failed attempts) compared between the two markings of each algorithm; the "
                       "marks are the same, so expected 0"});
    r1.rows.push_back({"7-1", "runs where OSP's replayed scratch baseline marks differently from its scratch run", "",
                       replayDiffers, "runs", n * kSides.size(),
                       "the replay that counts the every-attempt baseline, counting after failures only, against the "
                       "marks the scratch run made: expected 0"});
    return series;
}

/// Fig. 7-1: the reduction factor against the graph size, the thesis's values as rings.
viz::PlotSpec reductionPlot(const MarkingSeries& series, const FigureInfo& info, std::size_t n, std::uint64_t seed) {
    std::vector<double> xs;
    for (int s : kSides) xs.push_back(s * s);
    viz::Series thesis{"thesis (approx.)", viz::SeriesKind::Scatter, {}, {}, kGrey, 5, true};
    for (const ThesisValue& v : info.thesis)
        if (v.point) {
            thesis.x.push_back((*v.point)[0]);
            thesis.y.push_back((*v.point)[1]);
        }
    viz::PlotSpec p;
    p.title = "Fig. 7-1: marking reduction, incremental vs from scratch";
    p.subtitle = std::to_string(n) + " problems per size, seed " + std::to_string(seed) +
                 "; mean of per-search factors scratch / incremental marks (dashed: ratio of totals)";
    p.xLabel = "graph size (vertices)";
    p.yLabel = "reduction factor";
    p.series.push_back({"OSP", viz::SeriesKind::Line, xs, series.factor[0], kBlueSolid, 3.5});
    p.series.push_back({"P-DFS", viz::SeriesKind::Line, xs, series.factor[1], kOrangeSolid, 3.5});
    p.series.push_back({"", viz::SeriesKind::Line, xs, series.totalsRatio[0], kBlueSolid, 3.5, false, true});
    p.series.push_back({"", viz::SeriesKind::Line, xs, series.totalsRatio[1], kOrangeSolid, 3.5, false, true});
    p.series.push_back(std::move(thesis));
    p.yMin = 0;
    return p;
}

/// Fig. 7-2: mean marks per search, bars per size.
viz::PlotSpec marksPlot(const MarkingSeries& series, std::size_t n, std::uint64_t seed) {
    std::vector<double> idx;
    std::vector<std::string> categories;
    for (std::size_t s = 0; s < kSides.size(); ++s) {
        idx.push_back(static_cast<double>(s));
        categories.push_back(std::to_string(kSides[s] * kSides[s]));
    }
    viz::PlotSpec p;
    p.title = "Fig. 7-2: marks per search, OSP vs P-DFS (incremental marking)";
    p.subtitle = std::to_string(n) + " problems per size, seed " + std::to_string(seed);
    p.xLabel = "graph size (vertices)";
    p.yLabel = "mean marks per search";
    p.xCategories = categories;
    p.legend = viz::LegendPosition::TopLeft;
    p.series.push_back({"OSP", viz::SeriesKind::Bars, idx, series.meanMarks[0], kBlueSolid});
    p.series.push_back({"P-DFS", viz::SeriesKind::Bars, idx, series.meanMarks[1], kOrangeSolid});
    return p;
}

}  // namespace

std::vector<FigureResult> markingExperiment(const RunConfig& config) {
    const auto t0 = Clock::now();
    FigureResult r1{*findFigure("7-1"), {}, {}, 0}, r2{*findFigure("7-2"), {}, {}, 0};
    const std::size_t n = trialsOf(r1.info, config);
    const std::vector<MarkingOutcome> outcomes = runMarkingTrials(n, config);
    const MarkingSeries series = markingRows(outcomes, n, r1, r2);
    r1.pictures.push_back(plotPicture("fig7-1", reductionPlot(series, r1.info, n, config.seed)));
    r2.pictures.push_back(plotPicture("fig7-2", marksPlot(series, n, config.seed)));
    r1.seconds = r2.seconds = since(t0) / 2;
    return {r1, r2};
}

}  // namespace sensorplan::eval::detail
