#include "Comparison.h"

#include <cmath>

#include "FigureStyle.h"
#include "ProblemText.h"
#include "Trials.h"

namespace sensorplan::eval::detail {

PairOutcome pairOutcome(const SearchResult& a, const SearchResult& b) {
    PairOutcome o;
    o.a = static_cast<double>(a.moves);
    o.failedA = static_cast<double>(a.failedMoves);
    o.b = static_cast<double>(b.moves);
    o.failedB = static_cast<double>(b.failedMoves);
    return o;
}

namespace {

std::string formula(const Comparison& c, Normalise n, const std::string& what = "moves") {
    const std::string A = "mean " + c.nameA + " " + what, B = "mean " + c.nameB + " " + what;
    return n == Normalise::ByA ? "(" + B + " - " + A + ") / " + A : "(" + B + " - " + A + ") / " + B;
}

/// Delta-method standard error of the difference of @p n, in % of the base: D = mB / mA - 1 (ByA)
/// or 1 - mA / mB (SavingByB), so se(D) = se(mB / mA) or se(mA / mB).
double standardError(Normalise n, const std::vector<double>& a, const std::vector<double>& b) {
    return 100.0 * (n == Normalise::ByA ? ratioStandardError(b, a) : ratioStandardError(a, b));
}

std::string headlineName(const Comparison& c, Normalise n) {
    if (n == Normalise::SavingByB) return "moves saved by " + c.nameA + " vs " + c.nameB;
    return c.savingRow ? "moves: " + c.nameB + " vs " + c.nameA + ", normalised by " + c.nameA
                       : "moves: " + c.nameB + " vs " + c.nameA + " (average difference)";
}

}  // namespace

double difference(double meanA, double meanB, Normalise n) {
    const double base = n == Normalise::ByA ? meanA : meanB;
    return base > 0 ? 100.0 * (meanB - meanA) / base : 0.0;
}

std::vector<ResultRow> comparisonRows(const Comparison& c, const std::vector<PairOutcome>& outcomes) {
    std::vector<double> a, b, fa, fb, rel;
    double rejected = 0, incomplete = 0, aFewer = 0, bFewer = 0;
    for (const PairOutcome& o : outcomes) {
        a.push_back(o.a);
        b.push_back(o.b);
        fa.push_back(o.a + o.failedA);
        fb.push_back(o.b + o.failedB);
        if (o.a > 0) rel.push_back(100.0 * (o.b - o.a) / o.a);
        rejected += o.rejected;
        incomplete += o.incomplete ? 1 : 0;
        aFewer += o.a < o.b ? 1 : 0;
        bFewer += o.b < o.a ? 1 : 0;
    }
    const std::size_t n = outcomes.size();
    const double ma = mean(a), mb = mean(b);
    const Normalise headN = c.normalise;
    const Normalise otherN = headN == Normalise::ByA ? Normalise::SavingByB : Normalise::ByA;
    const auto seName = [](Normalise k) {
        return std::string("standard error of the ") + (k == Normalise::ByA ? "average difference" : "moves saved");
    };
    const std::string seDefinition =
        "delta-method standard error of the row above: repeating the experiment with other seeds, the value falls "
        "within 2 standard errors of its long-run mean about 95% of the time";
    std::vector<ResultRow> rows;
    const double headSe = standardError(headN, a, b);
    rows.push_back(
        {c.figure, headlineName(c, headN), c.thesis, difference(ma, mb, headN), "%", n,
         formula(c, headN) + " over " + std::to_string(n) + " problems; " + kMoveDefinition + ". " + c.problems, headSe,
         RowRole::Headline});
    rows.push_back({c.figure, seName(headN), "", headSe, "+/-%", n, seDefinition});
    if (c.savingRow) {
        const double otherSe = standardError(otherN, a, b);
        rows.push_back({c.figure, headlineName(c, otherN), c.thesis, difference(ma, mb, otherN), "%", n,
                        formula(c, otherN) + ": the share of " + c.nameB + "'s moves that " + c.nameA +
                            " saves (the other reading of \"X% better\"); same problems and moves",
                        otherSe, RowRole::Alternative});
        rows.push_back({c.figure, seName(otherN), "", otherSe, "+/-%", n, seDefinition});
    }
    rows.push_back({c.figure, "moves + failed attempts: " + c.nameB + " vs " + c.nameA, c.thesis,
                    difference(mean(fa), mean(fb), headN), "%", n,
                    formula(c, headN, "attempts") + "; " + kAttemptDefinition + "; same problems",
                    standardError(headN, fa, fb), RowRole::Alternative});
    rows.push_back({c.figure, "mean of per-problem (" + c.nameB + " - " + c.nameA + ") / " + c.nameA, c.thesis,
                    mean(rel), "%", rel.size(),
                    "average over problems of (" + c.nameB + " moves - " + c.nameA + " moves) / " + c.nameA +
                        " moves, problems where " + c.nameA + " made 0 moves left out",
                    standardErrorOfMean(rel), RowRole::Alternative});
    rows.push_back(
        {c.figure, "mean " + c.nameA + " moves", "", ma, "moves", n, kMoveDefinition, standardErrorOfMean(a)});
    rows.push_back(
        {c.figure, "mean " + c.nameB + " moves", "", mb, "moves", n, kMoveDefinition, standardErrorOfMean(b)});
    rows.push_back({c.figure, "problems where " + c.nameB + " made fewer moves", "",
                    n ? 100.0 * bFewer / static_cast<double>(n) : 0.0, "% of problems", n,
                    "share of problems with " + c.nameB + " moves < " + c.nameA + " moves (" +
                        std::to_string(static_cast<long long>(aFewer)) + " had " + c.nameA + " fewer, " +
                        std::to_string(static_cast<long long>(n - aFewer - bFewer)) + " equal)"});
    if (c.extra == ExtraRow::DrawsRejected)
        rows.push_back({c.figure, "draws rejected (goal unreachable or at the start)", "", rejected, "draws", n,
                        "whole problems redrawn before " + std::to_string(n) + " were accepted"});
    if (c.extra == ExtraRow::IncompleteRuns)
        rows.push_back({c.figure, "runs leaving reachable vertices unvisited", "", incomplete, "runs", n,
                        "problems where " + c.nameA + " or " + c.nameB +
                            " ended with a reachable vertex unvisited (oracle: BFS on the true graph); expected 0"});
    return rows;
}

ResultRow sensitivityRow(const Comparison& c, const std::vector<PairOutcome>& outcomes, const std::string& setting,
                         const std::string& problems) {
    std::vector<double> a, b;
    for (const PairOutcome& o : outcomes) {
        a.push_back(o.a);
        b.push_back(o.b);
    }
    const std::size_t n = outcomes.size();
    return {c.figure,
            "sensitivity, " + setting + ": " + headlineName(c, c.normalise),
            c.thesis,
            difference(mean(a), mean(b), c.normalise),
            "%",
            n,
            formula(c, c.normalise) + " over " + std::to_string(n) + " problems with one guessed setting changed; " +
                kMoveDefinition + ". " + problems,
            standardError(c.normalise, a, b),
            RowRole::Sensitivity};
}

FigurePicture scatterPicture(const FigureInfo& info, const Comparison& c, const std::vector<PairOutcome>& outcomes,
                             const std::vector<ResultRow>& rows, std::uint64_t seed) {
    viz::PlotSpec p;
    p.title = "Fig. " + info.id + ": " + info.title;
    p.subtitle = std::to_string(outcomes.size()) + " problems, seed " + std::to_string(seed) + "; " + rows[0].quantity +
                 " " + formatMeasured(rows[0]) + (c.thesis.empty() ? "" : " (thesis " + c.thesis + ")");
    p.xLabel = c.nameA + " moves";
    p.yLabel = c.nameB + " moves";
    p.diagonal = true;
    p.legend = viz::LegendPosition::BottomRight;
    viz::Series s;
    s.label = "one problem";
    s.kind = viz::SeriesKind::Scatter;
    s.color = kBlue;
    for (const PairOutcome& o : outcomes) {
        s.x.push_back(o.a);
        s.y.push_back(o.b);
    }
    p.series.push_back(std::move(s));
    return plotPicture("fig" + info.id, std::move(p));
}

PairOutcome ospVsPdfs(const GridFindProblem& p) {
    const Problem problem = findGoalProblem(p.start, p.goal);
    const SearchResult osp = searchGrid(Algorithm::Osp, p.world.grid, problem);
    const SearchResult pdfs = searchGrid(Algorithm::Pdfs, p.world.grid, problem);
    PairOutcome o = pairOutcome(osp, pdfs);
    o.rejected = static_cast<double>(p.rejectedDraws);
    return o;
}

}  // namespace sensorplan::eval::detail
