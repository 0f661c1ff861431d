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

/// Delta method: D = mB / mA - 1 (or 1 - mA / mB); its variance is that of the mean of the
/// residuals b - (mB / mA) a (or a - (mA / mB) b), divided by mA^2 (or mB^2). In % of the base.
double standardError(Normalise normalise, const std::vector<double>& a, const std::vector<double>& b, double ma,
                     double mb) {
    const std::size_t n = a.size();
    double var = 0;
    const double ratio = normalise == Normalise::ByA ? (ma > 0 ? mb / ma : 0) : (mb > 0 ? ma / mb : 0);
    std::vector<double> residual;
    for (std::size_t i = 0; i < n; ++i)
        residual.push_back(normalise == Normalise::ByA ? b[i] - ratio * a[i] : a[i] - ratio * b[i]);
    const double mr = mean(residual);
    for (double r : residual) var += (r - mr) * (r - mr);
    var = n > 1 ? var / static_cast<double>(n - 1) : 0.0;
    const double base = normalise == Normalise::ByA ? ma : mb;
    return base > 0 && n > 0 ? 100.0 * std::sqrt(var / static_cast<double>(n)) / base : 0.0;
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
    std::vector<ResultRow> rows;
    const std::string headline = c.normalise == Normalise::ByA
                                     ? "moves: " + c.nameB + " vs " + c.nameA + " (average difference)"
                                     : "moves saved by " + c.nameA + " vs " + c.nameB;
    rows.push_back(
        {c.figure, headline, c.thesis, difference(ma, mb, c.normalise), "%", n,
         formula(c, c.normalise) + " over " + std::to_string(n) + " problems; " + kMoveDefinition + ". " + c.problems});
    rows.push_back(
        {c.figure,
         "standard error of the " + std::string(c.normalise == Normalise::ByA ? "average difference" : "moves saved"),
         "", standardError(c.normalise, a, b, ma, mb), "+/-%", n,
         "delta-method standard error of the row above: repeating the experiment with other seeds, the "
         "value falls within 2 standard errors of its long-run mean about 95% of the time"});
    if (c.normalise == Normalise::SavingByB)
        rows.push_back({c.figure, "moves: " + c.nameB + " vs " + c.nameA + ", normalised by " + c.nameA, "",
                        difference(ma, mb, Normalise::ByA), "%", n,
                        formula(c, Normalise::ByA) + " (the other reading of \"X% better\"); same problems and moves"});
    rows.push_back({c.figure, "moves + failed attempts: " + c.nameB + " vs " + c.nameA, "",
                    difference(mean(fa), mean(fb), c.normalise), "%", n,
                    formula(c, c.normalise, "attempts") + "; " + kAttemptDefinition + "; same problems"});
    rows.push_back({c.figure, "mean of per-problem (" + c.nameB + " - " + c.nameA + ") / " + c.nameA, "", mean(rel),
                    "%", rel.size(),
                    "average over problems of (" + c.nameB + " moves - " + c.nameA + " moves) / " + c.nameA +
                        " moves, problems where " + c.nameA + " made 0 moves left out"});
    rows.push_back({c.figure, "mean " + c.nameA + " moves", "", ma, "moves", n, kMoveDefinition});
    rows.push_back({c.figure, "mean " + c.nameB + " moves", "", mb, "moves", n, kMoveDefinition});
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
