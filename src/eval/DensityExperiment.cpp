// Fig. 7-17: the OSP - P-DFS difference against the density of feasible paths.
#include <algorithm>
#include <cmath>

#include "Comparison.h"
#include "ExperimentList.h"
#include "FigureStyle.h"
#include "ProblemText.h"
#include "Trials.h"
#include "sensorplan/eval/EffectiveResistance.h"

namespace sensorplan::eval::detail {

namespace {

constexpr int kBins = 10;

const char* const kDensityDefinition =
    "density of feasible paths = R_opt / R_act: effective resistance between the start (source) and the "
    "grounded goal, every edge a unit resistor, in the optimistic graph (all grid edges) and in the actual "
    "graph (passable edges); Laplacian solved with Eigen's SimplicialLDLT";

/// The per-problem numbers: density and (P-DFS - OSP) / OSP moves in %, and their least-squares line.
struct DensityFit {
    std::vector<double> densities, rel;
    double meanDensity = 0, meanRel = 0, slope = 0;  ///< slope in % per unit of density
    double slopeError = 0;                           ///< its ordinary-least-squares standard error
};

DensityFit fitDensity(const std::vector<PairOutcome>& outcomes) {
    DensityFit f;
    for (const PairOutcome& o : outcomes) {
        f.densities.push_back(o.extra);
        f.rel.push_back(o.a > 0 ? 100.0 * (o.b - o.a) / o.a : 0.0);
    }
    f.meanDensity = mean(f.densities);
    f.meanRel = mean(f.rel);
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < f.densities.size(); ++i) {
        sxy += (f.densities[i] - f.meanDensity) * (f.rel[i] - f.meanRel);
        sxx += (f.densities[i] - f.meanDensity) * (f.densities[i] - f.meanDensity);
    }
    f.slope = sxx > 0 ? sxy / sxx : 0.0;
    double residuals = 0;
    for (std::size_t i = 0; i < f.densities.size(); ++i) {
        const double r = f.rel[i] - f.meanRel - f.slope * (f.densities[i] - f.meanDensity);
        residuals += r * r;
    }
    const std::size_t n = f.densities.size();
    f.slopeError = sxx > 0 && n > 2 ? std::sqrt(residuals / static_cast<double>(n - 2) / sxx) : 0.0;
    return f;
}

/// One row per non-empty density bin (bins of 0.1); returns the bars' plot (NaN for empty bins).
viz::PlotSpec binRowsAndPlot(const std::vector<PairOutcome>& outcomes, FigureResult& r, std::size_t n,
                             std::uint64_t seed) {
    std::vector<double> binA(kBins, 0), binB(kBins, 0), binN(kBins, 0);
    for (const PairOutcome& o : outcomes) {
        const int bin = std::clamp(static_cast<int>(o.extra * kBins), 0, kBins - 1);
        binA[bin] += o.a;
        binB[bin] += o.b;
        binN[bin] += 1;
    }
    std::vector<double> binX, binDiff;
    std::vector<std::string> categories;
    for (int b = 0; b < kBins; ++b) {
        const std::string range =
            "[" + formatFixed(b / 10.0, 1) + ", " + formatFixed((b + 1) / 10.0, 1) + (b + 1 == kBins ? "]" : ")");
        categories.push_back(formatFixed((b + 0.5) / 10.0, 2));
        const double d = difference(binA[b], binB[b], Normalise::ByA);
        binX.push_back(b);
        binDiff.push_back(binN[b] > 0 ? d : std::nan(""));
        if (binN[b] == 0) continue;
        r.rows.push_back(
            {"7-17", "moves: P-DFS vs OSP, density in " + range, "", d, "%", static_cast<std::size_t>(binN[b]),
             std::string("(mean P-DFS moves - mean OSP moves) / mean OSP moves over the problems whose density of "
                         "feasible paths lies in the bin named (bins of 0.1); ") +
                 kMoveDefinition});
    }
    viz::PlotSpec bars;
    bars.title = "Fig. 7-17: OSP vs P-DFS against the density of feasible paths";
    bars.subtitle = std::to_string(n) + " problems (20x20), seed " + std::to_string(seed) +
                    "; bar = (P-DFS - OSP) / OSP moves in the bin (thesis overall " + r.info.thesisValue() + ")";
    bars.xLabel = "density of feasible paths (bin centre)";
    bars.yLabel = "average difference (%)";
    bars.xCategories = categories;
    bars.horizontalLines = {0.0};
    bars.legend = viz::LegendPosition::TopRight;
    bars.series.push_back({"(P-DFS - OSP) / OSP", viz::SeriesKind::Bars, binX, binDiff, kBlueSolid});
    return bars;
}

/// The per-problem scatter of the difference against the density, with the fitted line.
viz::PlotSpec scatterPlot(const DensityFit& f, std::size_t n, std::uint64_t seed) {
    viz::PlotSpec scatter;
    scatter.title = "Fig. 7-17 (per problem): difference against density";
    scatter.subtitle = std::to_string(n) + " problems (20x20), seed " + std::to_string(seed) + "; slope " +
                       formatFixed(f.slope / 10.0, 2) + "% per 0.1 density";
    scatter.xLabel = "density of feasible paths";
    scatter.yLabel = "(P-DFS moves - OSP moves) / OSP moves (%)";
    scatter.horizontalLines = {0.0};
    scatter.series.push_back({"one problem", viz::SeriesKind::Scatter, f.densities, f.rel, kBlue});
    scatter.series.push_back({"least-squares fit",
                              viz::SeriesKind::Line,
                              {0.0, 1.0},
                              {f.meanRel - f.slope * f.meanDensity, f.meanRel + f.slope * (1.0 - f.meanDensity)},
                              kOrangeSolid,
                              0});
    return scatter;
}

}  // namespace

std::vector<FigureResult> densityExperiment(const RunConfig& config) {
    const auto t0 = Clock::now();
    const FigureInfo& info = *findFigure("7-17");
    const std::size_t n = trialsOf(info, config);
    const GridWorldSpec spec = square(20);
    const auto outcomes = runTrials<PairOutcome>("7-17", n, config, [&](std::size_t i) {
        Rng rng = Rng::forTrial(config.seed, "density", i);
        const GridFindProblem p = randomFindProblem(spec, rng);
        PairOutcome o = ospVsPdfs(p);
        o.extra = feasiblePathDensity(p.world.grid, p.start, {p.goal});
        return o;
    });
    const Comparison c{"7-17",        info.thesisValue(), "OSP", "P-DFS", findText(spec) + ". " + kDensityDefinition,
                       Normalise::ByA};
    FigureResult r{info, comparisonRows(c, outcomes), {}, 0};
    const viz::PlotSpec bars = binRowsAndPlot(outcomes, r, n, config.seed);
    const DensityFit fit = fitDensity(outcomes);
    r.rows.push_back({"7-17", "slope of per-problem difference on density", info.thesisValue("slope"), fit.slope / 10.0,
                      "% per 0.1 density", n,
                      "least-squares slope of (P-DFS moves - OSP moves) / OSP moves (in %) against the density, "
                      "per 0.1 of density; positive = P-DFS gains as the density falls; standard error: ordinary "
                      "least squares",
                      fit.slopeError / 10.0, RowRole::Headline});
    r.rows.push_back({"7-17", "mean density of feasible paths", "", fit.meanDensity, "", n, kDensityDefinition});
    r.pictures.push_back(plotPicture("fig7-17", bars));
    r.pictures.push_back(plotPicture("fig7-17-scatter", scatterPlot(fit, n, config.seed)));
    r.seconds = since(t0);
    return {r};
}

}  // namespace sensorplan::eval::detail
