#include "sensorplan/eval/Experiments.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "sensorplan/core/Error.h"
#include "sensorplan/eval/DiscWorld.h"
#include "sensorplan/eval/EffectiveResistance.h"
#include "sensorplan/eval/GridWorlds.h"
#include "sensorplan/eval/Random.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/Problem.h"
#include "sensorplan/search/Sensor.h"
#include "sensorplan/viz/GridPicture.h"
#include "sensorplan/viz/Plot.h"
#include "sensorplan/viz/SheetPicture.h"

namespace sensorplan::eval {

// ---------------------------------------------------------------------------------------------
// Parallel trials

void parallelFor(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& work,
                 const std::function<void(std::size_t, std::size_t)>& progress) {
    if (count == 0) return;
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, count));
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::size_t done = 0;
    std::mutex mutex;
    std::exception_ptr error;
    const auto worker = [&] {
        for (;;) {
            if (failed) return;
            const std::size_t i = next++;
            if (i >= count) return;
            try {
                work(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!error) error = std::current_exception();
                failed = true;
                return;
            }
            std::lock_guard<std::mutex> lock(mutex);
            ++done;
            if (progress) progress(done, count);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);
}

// ---------------------------------------------------------------------------------------------
// Formatting

std::string formatMeasured(const ResultRow& row) {
    char buf[64];
    if (row.unit == "%")
        std::snprintf(buf, sizeof buf, "%+.2f%%", row.measured);
    else if (row.unit == "x")
        std::snprintf(buf, sizeof buf, "%.1fx", row.measured);
    else if (row.unit == "+/-%")
        std::snprintf(buf, sizeof buf, "+/-%.2f%%", row.measured);
    else if (row.unit == "% of problems")
        std::snprintf(buf, sizeof buf, "%.1f%%", row.measured);
    else if (row.unit == "problems" || row.unit == "runs" || row.unit == "draws")
        std::snprintf(buf, sizeof buf, "%.0f", row.measured);
    else if (row.unit.empty())
        std::snprintf(buf, sizeof buf, "%.3f", row.measured);
    else
        std::snprintf(buf, sizeof buf, "%.1f", row.measured);
    return buf;
}

namespace {

using viz::Color;
using viz::PlotSpec;
using viz::Series;
using viz::SeriesKind;

const Color kBlue{0.12, 0.38, 0.70, 0.45};
const Color kOrange{0.85, 0.37, 0.05, 0.45};
const Color kGreen{0.10, 0.55, 0.25, 0.45};
const Color kBlueSolid{0.12, 0.38, 0.70, 1.0};
const Color kOrangeSolid{0.85, 0.37, 0.05, 1.0};
const Color kGrey{0.3, 0.3, 0.3, 1.0};

const char* kMoveDefinition =
    "moves = successful traversals, back-steps included; failed attempts (trial motions into an obstacle) not "
    "counted";
const char* kAttemptDefinition = "moves + failed attempts: every trial motion counts";

std::string number(double v, int digits = 1) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

template <class T, class Fn>
std::vector<T> runTrials(const std::string& label, std::size_t n, const RunConfig& config, Fn fn) {
    std::vector<T> out(n);
    parallelFor(
        n, config.threads, [&](std::size_t i) { out[i] = fn(i); },
        [&](std::size_t done, std::size_t total) {
            if (config.progress) config.progress(label, done, total);
        });
    return out;
}

SearchResult searchGrid(Algorithm algorithm, const GridGraph& grid, const Problem& problem,
                        MarkingKind marking = MarkingKind::Incremental, bool logAttempts = false) {
    GridSensor sensor(grid);
    SearchOptions options;
    options.marking = marking;
    options.logAttempts = logAttempts;
    return runSearch(algorithm, grid, sensor, problem, options);
}

Problem findGoalProblem(VertexId start, VertexId goal) {
    GoalSet goals;
    goals.addGoal(goal);
    return Problem::findGoal(start, goals);
}

std::string gridText(int side) {
    return std::to_string(side) + "x" + std::to_string(side);
}

std::string worldText(const GridWorldSpec& spec, const std::string& size = "") {
    std::string s = (size.empty() ? gridText(spec.width) : size) + " 4-connected grid; a fraction f ~ U[0, " +
                    number(spec.maxClosedFraction, 2) + "] of its edges closed by ";
    if (spec.obstacles == ObstacleKind::CutEdges)
        s += "small obstacles that each cut one edge (f E distinct random edges cut)";
    else
        s += "big obstacles: random " + std::to_string(spec.minClusterSide) + ".." +
             std::to_string(spec.maxClusterSide) +
             "-cell rectangles of blocked cells (each cuts every edge into it), added until f E edges are closed";
    return s;
}

std::string findText(const GridWorldSpec& spec, const std::string& size = "") {
    return worldText(spec, size) +
           "; start and goal uniform among free cells; world, start and goal redrawn until the goal is reachable "
           "(unreachable problems excluded)";
}

std::string coverText(const GridWorldSpec& spec) {
    return worldText(spec) +
           "; cover-goal: every cell but the start is a goal (ch. 7.4.5); start uniform among free cells; every "
           "problem kept (the robot covers the component it starts in)";
}

// ---------------------------------------------------------------------------------------------
// Comparisons of two algorithms on the same problems

struct PairOutcome {
    double a = 0, b = 0;              // moves
    double failedA = 0, failedB = 0;  // failed attempts
    double extra = 0;                 // figure-specific (density of feasible paths)
    bool incomplete = false;          // coverage: some reachable vertex left unvisited
    double rejected = 0;              // find-goal: draws thrown away
};

/// How the headline difference is normalised.
enum class Normalise {
    ByA,        ///< (mean B - mean A) / mean A: how much more B moves than A (A = OSP)
    SavingByB,  ///< (mean B - mean A) / mean B: the share of B's moves that A saves (B = DFS)
};

struct Comparison {
    std::string figure, thesis, nameA, nameB, problems;
    Normalise normalise = Normalise::ByA;
    bool findGoal = true;
    bool coverage = false;
};

double difference(double meanA, double meanB, Normalise n) {
    const double base = n == Normalise::ByA ? meanA : meanB;
    return base > 0 ? 100.0 * (meanB - meanA) / base : 0.0;
}

std::string formula(const Comparison& c, Normalise n, const std::string& what = "moves") {
    const std::string A = "mean " + c.nameA + " " + what, B = "mean " + c.nameB + " " + what;
    return n == Normalise::ByA ? "(" + B + " - " + A + ") / " + A : "(" + B + " - " + A + ") / " + B;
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
    {
        // Delta method: D = mB / mA - 1 (or 1 - mA / mB); its variance is that of the mean of the
        // residuals b - (mB / mA) a (or a - (mA / mB) b), divided by mA^2 (or mB^2).
        double var = 0;
        const double ratio = c.normalise == Normalise::ByA ? (ma > 0 ? mb / ma : 0) : (mb > 0 ? ma / mb : 0);
        std::vector<double> residual;
        for (std::size_t i = 0; i < n; ++i)
            residual.push_back(c.normalise == Normalise::ByA ? b[i] - ratio * a[i] : a[i] - ratio * b[i]);
        const double mr = mean(residual);
        for (double r : residual) var += (r - mr) * (r - mr);
        var = n > 1 ? var / static_cast<double>(n - 1) : 0.0;
        const double base = c.normalise == Normalise::ByA ? ma : mb;
        const double se = base > 0 && n > 0 ? 100.0 * std::sqrt(var / static_cast<double>(n)) / base : 0.0;
        rows.push_back({c.figure,
                        "standard error of the " +
                            std::string(c.normalise == Normalise::ByA ? "average difference" : "moves saved"),
                        "", se, "+/-%", n,
                        "delta-method standard error of the row above: repeating the experiment with other seeds, the "
                        "value falls within 2 standard errors of its long-run mean about 95% of the time"});
    }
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
    if (c.findGoal)
        rows.push_back({c.figure, "draws rejected (goal unreachable or at the start)", "", rejected, "draws", n,
                        "whole problems redrawn before " + std::to_string(n) + " were accepted"});
    if (c.coverage)
        rows.push_back({c.figure, "runs leaving reachable vertices unvisited", "", incomplete, "runs", n,
                        "problems where " + c.nameA + " or " + c.nameB +
                            " ended with a reachable vertex unvisited (oracle: BFS on the true graph); expected 0"});
    return rows;
}

FigurePicture plotPicture(const std::string& name, PlotSpec spec) {
    return {name, [spec](const std::string& path) { viz::drawPlot(spec, path); }};
}

FigurePicture scatterPicture(const FigureInfo& info, const Comparison& c, const std::vector<PairOutcome>& outcomes,
                             const std::vector<ResultRow>& rows, std::uint64_t seed) {
    PlotSpec p;
    p.title = "Fig. " + info.id + ": " + info.title;
    p.subtitle = std::to_string(outcomes.size()) + " problems, seed " + std::to_string(seed) + "; " + rows[0].quantity +
                 " " + formatMeasured(rows[0]) + (c.thesis.empty() ? "" : " (thesis " + c.thesis + ")");
    p.xLabel = c.nameA + " moves";
    p.yLabel = c.nameB + " moves";
    p.diagonal = true;
    p.legend = viz::LegendPosition::BottomRight;
    Series s;
    s.label = "one problem";
    s.kind = SeriesKind::Scatter;
    s.color = kBlue;
    for (const PairOutcome& o : outcomes) {
        s.x.push_back(o.a);
        s.y.push_back(o.b);
    }
    p.series.push_back(std::move(s));
    return plotPicture("fig" + info.id, std::move(p));
}

std::size_t trialsOf(const FigureInfo& info, const RunConfig& config) {
    return config.trials ? *config.trials : info.trials;
}

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---------------------------------------------------------------------------------------------
// The experiments. Each returns the results of the figures it makes, all of them; runFigures
// keeps the ones asked for.

using Experiment = std::vector<FigureResult> (*)(const RunConfig&);

// Figs. 7-1, 7-2: marks made by scratch and incremental marking, OSP and P-DFS, five sizes.
std::vector<FigureResult> markingExperiment(const RunConfig& config) {
    const auto t0 = Clock::now();
    const FigureInfo& f1 = *findFigure("7-1");
    const FigureInfo& f2 = *findFigure("7-2");
    const std::size_t n = trialsOf(f1, config);
    const std::vector<int> sides{10, 20, 30, 40, 60};
    struct Outcome {
        double marks[2][2] = {{0, 0}, {0, 0}};  // [algorithm: OSP, P-DFS][marking: scratch, incremental]
        bool sameMoves = true;
    };
    const auto outcomes = runTrials<Outcome>("7-1/7-2", n * sides.size(), config, [&](std::size_t i) {
        const int side = sides[i / n];
        GridWorldSpec spec;
        spec.width = spec.height = side;
        Rng rng = Rng::forTrial(config.seed, "marking-" + std::to_string(side), i % n);
        const GridFindProblem p = randomFindProblem(spec, rng);
        Outcome o;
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
        return o;
    });

    GridWorldSpec base;
    const std::string problems = "Find-goal problems: " + findText(base, "square grid of the size named,");
    FigureResult r1{f1, {}, {}, 0}, r2{f2, {}, {}, 0};
    const char* names[2] = {"OSP", "P-DFS"};
    std::vector<double> factor[2], meanMarks[2];
    double differing = 0;
    for (std::size_t s = 0; s < sides.size(); ++s) {
        double total[2][2] = {{0, 0}, {0, 0}};
        for (std::size_t k = 0; k < n; ++k) {
            const Outcome& o = outcomes[s * n + k];
            for (int a = 0; a < 2; ++a)
                for (int m = 0; m < 2; ++m) total[a][m] += o.marks[a][m];
            differing += o.sameMoves ? 0 : 1;
        }
        const int vertices = sides[s] * sides[s];
        for (int a = 0; a < 2; ++a) {
            factor[a].push_back(total[a][1] > 0 ? total[a][0] / total[a][1] : 0.0);
            meanMarks[a].push_back(total[a][1] / static_cast<double>(n));
            const std::string thesis = vertices == 100 ? "~20x" : vertices == 3600 ? "~200x" : "";
            r1.rows.push_back(
                {"7-1",
                 std::string("marking reduction factor, ") + names[a] + ", " + std::to_string(vertices) + " vertices",
                 thesis, factor[a].back(), "x", n,
                 "total marks with from-scratch marking (full BFS whenever knowledge changed) / total "
                 "marks with ch. 6 incremental repair, same problems; a mark = one assignment of a "
                 "mark value, goals' zeros included. " +
                     problems});
        }
        r2.rows.push_back({"7-2", "marks P-DFS / OSP, " + std::to_string(vertices) + " vertices (incremental marking)",
                           "~1 (about the same)", meanMarks[1].back() / std::max(1e-9, meanMarks[0].back()), "x", n,
                           "mean marks of P-DFS / mean marks of OSP, both with ch. 6 incremental marking, same "
                           "problems as fig. 7-1"});
        for (int a = 0; a < 2; ++a)
            r2.rows.push_back({"7-2",
                               std::string("mean marks, ") + names[a] + ", " + std::to_string(vertices) + " vertices",
                               "", meanMarks[a].back(), "marks", n, "incremental marking; marks per search"});
    }
    r1.rows.push_back({"7-1", "runs where scratch and incremental marking moved differently", "", differing, "runs",
                       n * sides.size(),
                       "trajectories (and failed attempts) compared between the two markings of each algorithm; the "
                       "marks are the same, so expected 0"});

    std::vector<double> xs;
    std::vector<std::string> categories;
    for (int s : sides) {
        xs.push_back(s * s);
        categories.push_back(std::to_string(s * s));
    }
    PlotSpec p1;
    p1.title = "Fig. 7-1: marking reduction, incremental vs from scratch";
    p1.subtitle = std::to_string(n) + " problems per size, seed " + std::to_string(config.seed) +
                  "; factor = scratch marks / incremental marks";
    p1.xLabel = "graph size (vertices)";
    p1.yLabel = "reduction factor";
    p1.series.push_back({"OSP", SeriesKind::Line, xs, factor[0], kBlueSolid, 3.5});
    p1.series.push_back({"P-DFS", SeriesKind::Line, xs, factor[1], kOrangeSolid, 3.5});
    p1.series.push_back({"thesis (approx.)", SeriesKind::Scatter, {100, 3600}, {20, 200}, kGrey, 5, true});
    p1.yMin = 0;
    r1.pictures.push_back(plotPicture("fig7-1", p1));

    PlotSpec p2;
    p2.title = "Fig. 7-2: marks per search, OSP vs P-DFS (incremental marking)";
    p2.subtitle = std::to_string(n) + " problems per size, seed " + std::to_string(config.seed);
    p2.xLabel = "graph size (vertices)";
    p2.yLabel = "mean marks per search";
    p2.xCategories = categories;
    p2.legend = viz::LegendPosition::TopLeft;
    std::vector<double> idx;
    for (std::size_t s = 0; s < sides.size(); ++s) idx.push_back(static_cast<double>(s));
    p2.series.push_back({"OSP", SeriesKind::Bars, idx, meanMarks[0], kBlueSolid});
    p2.series.push_back({"P-DFS", SeriesKind::Bars, idx, meanMarks[1], kOrangeSolid});
    r2.pictures.push_back(plotPicture("fig7-2", p2));

    r1.seconds = r2.seconds = since(t0) / 2;
    return {r1, r2};
}

// Figs. 7-3, 7-4: P-DFS and OSP against DFS without pruning, same problems.
std::vector<FigureResult> dfsExperiment(const RunConfig& config) {
    const auto t0 = Clock::now();
    const FigureInfo& f3 = *findFigure("7-3");
    const FigureInfo& f4 = *findFigure("7-4");
    const std::size_t n = trialsOf(f3, config);
    const GridWorldSpec spec;
    struct Outcome {
        PairOutcome pdfs, osp;  // a = P-DFS or OSP, b = DFS
    };
    const auto outcomes = runTrials<Outcome>("7-3/7-4", n, config, [&](std::size_t i) {
        Rng rng = Rng::forTrial(config.seed, "dfs", i);
        const GridFindProblem p = randomFindProblem(spec, rng);
        const Problem problem = findGoalProblem(p.start, p.goal);
        const SearchResult osp = searchGrid(Algorithm::Osp, p.world.grid, problem);
        const SearchResult pdfs = searchGrid(Algorithm::Pdfs, p.world.grid, problem);
        const SearchResult dfs = searchGrid(Algorithm::Dfs, p.world.grid, problem);
        Outcome o;
        const auto pair = [&](const SearchResult& a) {
            PairOutcome x;
            x.a = static_cast<double>(a.moves);
            x.failedA = static_cast<double>(a.failedMoves);
            x.b = static_cast<double>(dfs.moves);
            x.failedB = static_cast<double>(dfs.failedMoves);
            x.rejected = static_cast<double>(p.rejectedDraws);
            return x;
        };
        o.pdfs = pair(pdfs);
        o.osp = pair(osp);
        return o;
    });
    std::vector<PairOutcome> pdfs, osp;
    for (const Outcome& o : outcomes) {
        pdfs.push_back(o.pdfs);
        osp.push_back(o.osp);
    }
    const Comparison c3{"7-3", "~40%", "P-DFS", "DFS", findText(spec), Normalise::SavingByB, true, false};
    const Comparison c4{"7-4", "~45%", "OSP", "DFS", findText(spec), Normalise::SavingByB, true, false};
    FigureResult r3{f3, comparisonRows(c3, pdfs), {}, 0}, r4{f4, comparisonRows(c4, osp), {}, 0};
    r3.pictures.push_back(scatterPicture(f3, c3, pdfs, r3.rows, config.seed));
    r4.pictures.push_back(scatterPicture(f4, c4, osp, r4.rows, config.seed));
    r3.seconds = r4.seconds = since(t0) / 2;
    return {r3, r4};
}

/// One find-goal problem solved by OSP (a) and P-DFS (b).
PairOutcome ospVsPdfs(const GridFindProblem& p) {
    const Problem problem = findGoalProblem(p.start, p.goal);
    const SearchResult osp = searchGrid(Algorithm::Osp, p.world.grid, problem);
    const SearchResult pdfs = searchGrid(Algorithm::Pdfs, p.world.grid, problem);
    PairOutcome o;
    o.a = static_cast<double>(osp.moves);
    o.failedA = static_cast<double>(osp.failedMoves);
    o.b = static_cast<double>(pdfs.moves);
    o.failedB = static_cast<double>(pdfs.failedMoves);
    o.rejected = static_cast<double>(p.rejectedDraws);
    return o;
}

// OSP vs P-DFS find-goal on one world kind (figs. 7-10, 7-11, 7-12, 7-15, 7-16).
FigureResult findGoalComparison(const RunConfig& config, const std::string& id, const GridWorldSpec& spec,
                                const std::string& thesis) {
    const auto t0 = Clock::now();
    const FigureInfo& info = *findFigure(id);
    const std::size_t n = trialsOf(info, config);
    const auto outcomes = runTrials<PairOutcome>(id, n, config, [&](std::size_t i) {
        Rng rng = Rng::forTrial(config.seed, "find-" + id, i);
        const GridFindProblem p = randomFindProblem(spec, rng);
        return ospVsPdfs(p);
    });
    const Comparison c{id, thesis, "OSP", "P-DFS", findText(spec), Normalise::ByA, true, false};
    FigureResult r{info, comparisonRows(c, outcomes), {}, 0};
    r.pictures.push_back(scatterPicture(info, c, outcomes, r.rows, config.seed));
    r.seconds = since(t0);
    return r;
}

GridWorldSpec square(int side, ObstacleKind kind = ObstacleKind::CutEdges) {
    GridWorldSpec s;
    s.width = s.height = side;
    s.obstacles = kind;
    return s;
}

std::vector<FigureResult> fig710(const RunConfig& c) {
    return {findGoalComparison(c, "7-10", square(10), "3.97%")};
}
std::vector<FigureResult> fig711(const RunConfig& c) {
    return {findGoalComparison(c, "7-11", square(20), "5.23%")};
}
std::vector<FigureResult> fig712(const RunConfig& c) {
    return {findGoalComparison(c, "7-12", square(30), "5.66%")};
}
std::vector<FigureResult> fig715(const RunConfig& c) {
    return {findGoalComparison(c, "7-15", square(20), "5.01%")};
}
std::vector<FigureResult> fig716(const RunConfig& c) {
    return {findGoalComparison(c, "7-16", square(20, ObstacleKind::BlockedClusters), "5.77%")};
}

// Fig. 7-17: the OSP - P-DFS difference against the density of feasible paths.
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
    const std::string densityDefinition =
        "density of feasible paths = R_opt / R_act: effective resistance between the start (source) and the "
        "grounded goal, every edge a unit resistor, in the optimistic graph (all grid edges) and in the actual "
        "graph (passable edges); Laplacian solved with Eigen's SimplicialLDLT";
    const Comparison c{"7-17",         "4.89%", "OSP", "P-DFS", findText(spec) + ". " + densityDefinition,
                       Normalise::ByA, true,    false};
    FigureResult r{info, comparisonRows(c, outcomes), {}, 0};

    // Per density bin.
    constexpr int kBins = 10;
    std::vector<double> binA(kBins, 0), binB(kBins, 0), binN(kBins, 0);
    std::vector<double> densities, rel;
    for (const PairOutcome& o : outcomes) {
        const int bin = std::clamp(static_cast<int>(o.extra * kBins), 0, kBins - 1);
        binA[bin] += o.a;
        binB[bin] += o.b;
        binN[bin] += 1;
        densities.push_back(o.extra);
        rel.push_back(o.a > 0 ? 100.0 * (o.b - o.a) / o.a : 0.0);
    }
    std::vector<double> binX, binDiff;
    std::vector<std::string> categories;
    for (int b = 0; b < kBins; ++b) {
        const std::string range = "[" + number(b / 10.0) + ", " + number((b + 1) / 10.0) + (b + 1 == kBins ? "]" : ")");
        categories.push_back(number((b + 0.5) / 10.0, 2));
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
    // Least-squares slope of the per-problem difference on the density.
    const double md = mean(densities), mr = mean(rel);
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < densities.size(); ++i) {
        sxy += (densities[i] - md) * (rel[i] - mr);
        sxx += (densities[i] - md) * (densities[i] - md);
    }
    const double slope = sxx > 0 ? sxy / sxx : 0.0;
    r.rows.push_back({"7-17", "slope of per-problem difference on density", "> 0 (P-DFS gains at low density)",
                      slope / 10.0, "% per 0.1 density", n,
                      "least-squares slope of (P-DFS moves - OSP moves) / OSP moves (in %) against the density, "
                      "per 0.1 of density; positive = P-DFS gains as the density falls"});
    r.rows.push_back({"7-17", "mean density of feasible paths", "", md, "", n, densityDefinition});

    PlotSpec bars;
    bars.title = "Fig. 7-17: OSP vs P-DFS against the density of feasible paths";
    bars.subtitle = std::to_string(n) + " problems (20x20), seed " + std::to_string(config.seed) +
                    "; bar = (P-DFS - OSP) / OSP moves in the bin (thesis overall 4.89%)";
    bars.xLabel = "density of feasible paths (bin centre)";
    bars.yLabel = "average difference (%)";
    bars.xCategories = categories;
    bars.horizontalLines = {0.0};
    bars.legend = viz::LegendPosition::TopRight;
    bars.series.push_back({"(P-DFS - OSP) / OSP", SeriesKind::Bars, binX, binDiff, kBlueSolid});
    r.pictures.push_back(plotPicture("fig7-17", bars));

    PlotSpec scatter;
    scatter.title = "Fig. 7-17 (per problem): difference against density";
    scatter.subtitle = std::to_string(n) + " problems (20x20), seed " + std::to_string(config.seed) + "; slope " +
                       number(slope / 10.0, 2) + "% per 0.1 density";
    scatter.xLabel = "density of feasible paths";
    scatter.yLabel = "(P-DFS moves - OSP moves) / OSP moves (%)";
    scatter.horizontalLines = {0.0};
    scatter.series.push_back({"one problem", SeriesKind::Scatter, densities, rel, kBlue});
    scatter.series.push_back({"least-squares fit",
                              SeriesKind::Line,
                              {0.0, 1.0},
                              {mr - slope * md, mr + slope * (1.0 - md)},
                              kOrangeSolid,
                              0});
    r.pictures.push_back(plotPicture("fig7-17-scatter", scatter));
    r.seconds = since(t0);
    return {r};
}

// Figs. 7-18 .. 7-21: coverage. @p b is P-DFS or P-DFS forgetting its tree at each goal.
FigureResult coverageComparison(const RunConfig& config, const std::string& id, int side, Algorithm bAlgorithm,
                                const std::string& thesis) {
    const auto t0 = Clock::now();
    const FigureInfo& info = *findFigure(id);
    const std::size_t n = trialsOf(info, config);
    const GridWorldSpec spec = square(side);
    struct Outcome {
        PairOutcome forget, plain;  // b = bAlgorithm; plain: b = P-DFS (for 7-21's reference row)
    };
    const bool forget = bAlgorithm == Algorithm::PdfsForget;
    const auto outcomes = runTrials<Outcome>(id, n, config, [&](std::size_t i) {
        Rng rng = Rng::forTrial(config.seed, "cover-" + id, i);
        const GridCoverProblem p = randomCoverProblem(spec, rng);
        const Problem problem = Problem::coverGoal(p.world.grid, p.start);
        const std::vector<char> reach = reachableCells(p.world.grid, p.start);
        const auto reachable = static_cast<std::uint64_t>(std::count(reach.begin(), reach.end(), 1));
        const SearchResult osp = searchGrid(Algorithm::Osp, p.world.grid, problem);
        const SearchResult b = searchGrid(bAlgorithm, p.world.grid, problem);
        Outcome o;
        o.forget.a = static_cast<double>(osp.moves);
        o.forget.failedA = static_cast<double>(osp.failedMoves);
        o.forget.b = static_cast<double>(b.moves);
        o.forget.failedB = static_cast<double>(b.failedMoves);
        o.forget.incomplete = osp.covered != reachable || b.covered != reachable;
        if (forget) {
            const SearchResult plain = searchGrid(Algorithm::Pdfs, p.world.grid, problem);
            o.plain = o.forget;
            o.plain.b = static_cast<double>(plain.moves);
            o.plain.failedB = static_cast<double>(plain.failedMoves);
            o.plain.incomplete = osp.covered != reachable || plain.covered != reachable;
        }
        return o;
    });
    std::vector<PairOutcome> pairs, plain;
    for (const Outcome& o : outcomes) {
        pairs.push_back(o.forget);
        plain.push_back(o.plain);
    }
    const std::string nameB = forget ? "P-DFS-forget" : "P-DFS";
    const std::string problems =
        coverText(spec) + (forget ? ". P-DFS-forget: P-DFS that forgets its visited tree (restarts the tree at the "
                                    "current vertex) each time it reaches a goal"
                                  : "");
    const Comparison c{id, thesis, "OSP", nameB, problems, Normalise::ByA, false, true};
    FigureResult r{info, comparisonRows(c, pairs), {}, 0};
    if (forget) {
        const Comparison ref{id,
                             "",
                             "OSP",
                             "P-DFS",
                             "same problems, P-DFS keeping its tree (as figs. 7-18 .. 7-20)",
                             Normalise::ByA,
                             false,
                             false};
        const std::vector<ResultRow> refRows = comparisonRows(ref, plain);
        ResultRow row = refRows[0];
        row.quantity = "reference: moves, P-DFS (keeping its tree) vs OSP, same problems";
        r.rows.push_back(row);
    }
    r.pictures.push_back(scatterPicture(info, c, pairs, r.rows, config.seed));
    r.seconds = since(t0);
    return r;
}

std::vector<FigureResult> fig718(const RunConfig& c) {
    return {coverageComparison(c, "7-18", 10, Algorithm::Pdfs, "12.40%")};
}
std::vector<FigureResult> fig719(const RunConfig& c) {
    return {coverageComparison(c, "7-19", 20, Algorithm::Pdfs, "15.49%")};
}
std::vector<FigureResult> fig720(const RunConfig& c) {
    return {coverageComparison(c, "7-20", 30, Algorithm::Pdfs, "16.31%")};
}
std::vector<FigureResult> fig721(const RunConfig& c) {
    return {coverageComparison(c, "7-21", 20, Algorithm::PdfsForget, "1.78%")};
}

// Figs. 7-22, 7-23: the 2-link arm on its sheet graph among random discs.
std::string armText(const ArmWorldSpec& s, const SheetGraph& g) {
    return "planar 2-link arm, links " + number(s.link1, 0) + " and " + number(s.link2, 0) + ", both joints in [-" +
           number(s.jointLimit / kPi * 3, 0) + "pi/3, " + number(s.jointLimit / kPi * 3, 0) +
           "pi/3], base at the centre of a " + gridText(s.gridSide) + " task grid of " + number(s.cellSize, 1) +
           " m cells; joint graph = SheetGraph (elbow-up and elbow-down sheets, " + std::to_string(g.idBound()) +
           " vertices, " + std::to_string(g.edgeCount()) + " edges incl. " + std::to_string(g.crossEdgeCount()) +
           " cross edges). Obstacles: random discs in the task plane (radius " + number(s.minRadius, 1) + ".." +
           number(s.maxRadius, 1) + " m, centre uniform over the grid, at least " + number(s.baseClearance, 1) +
           " m clear of the base), added until a fraction f ~ U[0, " + number(s.maxClosedFraction, 2) +
           "] of the joint graph's edges is closed (as the grid worlds); the sensor closes a joint-space edge when a "
           "link segment touches a disc anywhere "
           "along the straight joint motion (sampled every " +
           number(s.motionStep, 2) + " rad)";
}

std::vector<FigureResult> armExperiment(const RunConfig& config, bool coverage) {
    const auto t0 = Clock::now();
    const std::string id = coverage ? "7-23" : "7-22";
    const FigureInfo& info = *findFigure(id);
    const std::size_t n = trialsOf(info, config);
    const ArmWorldSpec spec;
    const PlanarArm arm = thesisArm(spec);
    const SheetGraph graph(thesisTaskGrid(spec), arm);
    const auto outcomes = runTrials<PairOutcome>(id, n, config, [&](std::size_t i) {
        Rng rng = Rng::forTrial(config.seed, "arm-" + id, i);
        PairOutcome o;
        std::vector<Disc> discs;
        Problem problem;
        if (coverage) {
            ArmCoverProblem p = randomArmCoverProblem(spec, graph, rng);
            discs = p.discs;
            problem = Problem::coverGoal(p.start, GoalSet::fromGroups(graph.taskGroups().groups()));
        } else {
            ArmFindProblem p = randomArmFindProblem(spec, graph, rng);
            discs = p.discs;
            problem = Problem::findGoal(p.start, GoalSet::fromGroups({graph.group(p.goalCell)}));
            o.rejected = static_cast<double>(p.rejectedDraws);
        }
        const DiscWorld world(arm, discs);
        SheetDiscSensor sensor(graph, world, spec.motionStep);
        const SearchResult osp = runSearch(Algorithm::Osp, graph, sensor, problem);
        const SearchResult pdfs = runSearch(Algorithm::Pdfs, graph, sensor, problem);
        o.a = static_cast<double>(osp.moves);
        o.failedA = static_cast<double>(osp.failedMoves);
        o.b = static_cast<double>(pdfs.moves);
        o.failedB = static_cast<double>(pdfs.failedMoves);
        if (coverage) {
            // Complete coverage: every task cell with a reachable vertex has a visited vertex.
            const std::vector<char> reach = sensor.reachable(problem.start);
            std::vector<char> need(graph.grid().cellCount(), 0), gotA(need), gotB(need);
            for (VertexId v = 0; v < graph.idBound(); ++v)
                if (reach[v]) need[graph.cell(v)] = 1;
            for (VertexId v : osp.trajectory) gotA[graph.cell(v)] = 1;
            for (VertexId v : pdfs.trajectory) gotB[graph.cell(v)] = 1;
            o.incomplete = need != gotA || need != gotB;
        }
        return o;
    });
    const std::string problems =
        armText(spec, graph) +
        (coverage ? ". Cover-goal: one goal group per task cell (all joint vertices of the cell); reaching any "
                    "vertex of a group retires it; the start's cell is covered from the outset; start uniform "
                    "among collision-free vertices; every problem kept"
                  : ". Find-goal: start uniform among collision-free vertices, goal = a task cell (its group: all "
                    "joint vertices of the cell) uniform among cells with an IK solution; discs, start and goal "
                    "redrawn until some vertex of the group is reachable (unreachable problems excluded)");
    const Comparison c{id, coverage ? "14.3%" : "5.87%", "OSP", "P-DFS", problems, Normalise::ByA, !coverage, coverage};
    FigureResult r{info, comparisonRows(c, outcomes), {}, 0};
    r.pictures.push_back(scatterPicture(info, c, outcomes, r.rows, config.seed));

    // One example exploration (trial 0) for each algorithm, drawn on the sheets.
    for (Algorithm a : {Algorithm::Osp, Algorithm::Pdfs}) {
        const std::uint64_t seed = config.seed;
        r.pictures.push_back({"fig" + id + "-example-" + toString(a), [=, &info](const std::string& path) {
                                  const ArmWorldSpec s;
                                  const PlanarArm arm2 = thesisArm(s);
                                  const SheetGraph g(thesisTaskGrid(s), arm2);
                                  Rng rng = Rng::forTrial(seed, "arm-" + id, 0);
                                  viz::SheetPictureOptions options;
                                  Problem problem;
                                  if (coverage) {
                                      ArmCoverProblem p = randomArmCoverProblem(s, g, rng);
                                      options.discs = p.discs;
                                      problem = Problem::coverGoal(p.start, GoalSet::fromGroups(g.taskGroups().groups()));
                                  } else {
                                      ArmFindProblem p = randomArmFindProblem(s, g, rng);
                                      options.discs = p.discs;
                                      options.goalCell = p.goalCell;
                                      problem = Problem::findGoal(p.start, GoalSet::fromGroups({g.group(p.goalCell)}));
                                  }
                                  const DiscWorld world(arm2, options.discs);
                                  SheetDiscSensor sensor(g, world, s.motionStep);
                                  SearchOptions so;
                                  so.logAttempts = true;
                                  const SearchResult res = runSearch(a, g, sensor, problem, so);
                                  options.title = "Fig. " + info.id + " example (trial 0, seed " +
                                                  std::to_string(seed) +
                                                  "): " + (a == Algorithm::Osp ? "OSP" : "P-DFS");
                                  viz::drawSheetExploration(g, res, options, path);
                              }});
    }
    r.seconds = since(t0);
    return {r};
}

std::vector<FigureResult> fig722(const RunConfig& c) {
    return armExperiment(c, false);
}
std::vector<FigureResult> fig723(const RunConfig& c) {
    return armExperiment(c, true);
}

// Figs. 7-6 .. 7-9: single explorations where one algorithm clearly beats the other (ch. 7.4.1).
std::vector<FigureResult> examplesExperiment(const RunConfig& config) {
    const auto t0 = Clock::now();
    const FigureInfo* infos[4] = {findFigure("7-6"), findFigure("7-7"), findFigure("7-8"), findFigure("7-9")};
    const std::size_t limit = trialsOf(*infos[0], config);
    const GridWorldSpec spec = square(10);
    // The first problem (in trial order) where P-DFS needs >= 30% (and >= 6) more moves than OSP,
    // and the first where OSP needs that many more than P-DFS.
    struct Found {
        std::size_t index = 0;
        bool found = false;
    } ospWins, pdfsWins;
    std::size_t examined = 0;
    for (std::size_t i = 0; i < limit && !(ospWins.found && pdfsWins.found); ++i) {
        ++examined;
        Rng rng = Rng::forTrial(config.seed, "examples", i);
        const GridFindProblem p = randomFindProblem(spec, rng);
        const Problem problem = findGoalProblem(p.start, p.goal);
        const double osp = static_cast<double>(searchGrid(Algorithm::Osp, p.world.grid, problem).moves);
        const double pdfs = static_cast<double>(searchGrid(Algorithm::Pdfs, p.world.grid, problem).moves);
        if (!ospWins.found && pdfs >= std::max(osp * 1.3, osp + 6)) ospWins = {i, true};
        if (!pdfsWins.found && osp >= std::max(pdfs * 1.3, pdfs + 6)) pdfsWins = {i, true};
    }
    std::vector<FigureResult> out;
    const Found* which[4] = {&ospWins, &ospWins, &pdfsWins, &pdfsWins};
    const Algorithm algorithms[4] = {Algorithm::Osp, Algorithm::Pdfs, Algorithm::Pdfs, Algorithm::Osp};
    const char* roles[4] = {"OSP, the efficient run", "P-DFS, the inefficient run on the same problem",
                            "P-DFS, the efficient run", "OSP, the inefficient run on the same problem"};
    for (int k = 0; k < 4; ++k) {
        FigureResult r{*infos[k], {}, {}, 0};
        const std::string name = algorithms[k] == Algorithm::Osp ? "OSP" : "P-DFS";
        if (!which[k]->found) {
            r.rows.push_back({infos[k]->id, "no example found", "", static_cast<double>(examined), "problems", examined,
                              "no problem among those examined met the criterion (difference >= 30% and >= 6 moves)"});
            out.push_back(std::move(r));
            continue;
        }
        Rng rng = Rng::forTrial(config.seed, "examples", which[k]->index);
        const GridFindProblem p = randomFindProblem(spec, rng);
        const SearchResult res =
            searchGrid(algorithms[k], p.world.grid, findGoalProblem(p.start, p.goal), MarkingKind::Incremental, true);
        r.rows.push_back(
            {infos[k]->id, name + " moves in the example (" + roles[k] + ")", "", double(res.moves), "moves", 1,
             "example = problem " + std::to_string(which[k]->index) + " of the stream, the first where " +
                 (k < 2 ? "P-DFS needs >= 30% and >= 6 more moves than OSP"
                        : "OSP needs >= 30% and >= 6 more moves than P-DFS") +
                 "; " + std::to_string(examined) + " problems examined; " + findText(spec) + "; " + kMoveDefinition});
        r.rows.push_back({infos[k]->id, name + " failed attempts in the example", "", double(res.failedMoves),
                          "attempts", 1, "trial motions into an obstacle (each closed an edge)"});
        viz::GridPictureOptions options;
        options.goals = {p.goal};
        options.title = "Fig. " + infos[k]->id + ": " + roles[k] + " (problem " + std::to_string(which[k]->index) +
                        ", seed " + std::to_string(config.seed) + ")";
        options.caption = name + ": " + std::to_string(res.moves) + " moves, " + std::to_string(res.failedMoves) +
                          " failed attempts" + (res.reached ? ", goal reached" : "");
        const GridGraph grid = p.world.grid;
        r.pictures.push_back({"fig" + infos[k]->id, [grid, res, options](const std::string& path) {
                                  viz::drawGridExploration(grid, res, options, path);
                              }});
        out.push_back(std::move(r));
    }
    for (FigureResult& r : out) r.seconds = since(t0) / 4;
    return out;
}

struct ExperimentEntry {
    std::vector<std::string> figures;
    Experiment run;
};

const std::vector<ExperimentEntry>& experiments() {
    static const std::vector<ExperimentEntry> all = {
        {{"7-1", "7-2"}, markingExperiment},
        {{"7-3", "7-4"}, dfsExperiment},
        {{"7-6", "7-7", "7-8", "7-9"}, examplesExperiment},
        {{"7-10"}, fig710},
        {{"7-11"}, fig711},
        {{"7-12"}, fig712},
        {{"7-15"}, fig715},
        {{"7-16"}, fig716},
        {{"7-17"}, densityExperiment},
        {{"7-18"}, fig718},
        {{"7-19"}, fig719},
        {{"7-20"}, fig720},
        {{"7-21"}, fig721},
        {{"7-22"}, fig722},
        {{"7-23"}, fig723},
    };
    return all;
}

}  // namespace

const std::vector<FigureInfo>& figureCatalogue() {
    static const std::vector<FigureInfo> all = {
        {"7-1", "marking reduction, incremental vs from scratch", 1000,
         "1000 find-goal problems on each of 10x10, 20x20, 30x30, 40x40, 60x60 grids; OSP and P-DFS"},
        {"7-2", "marks, OSP vs P-DFS (incremental marking)", 1000, "the problems of fig. 7-1"},
        {"7-3", "P-DFS vs DFS without pruning", 750, "750 find-goal problems, 20x20, random cut edges"},
        {"7-4", "OSP vs DFS without pruning", 750, "the problems of fig. 7-3"},
        {"7-6", "an efficient OSP exploration", 1000, "first 10x10 problem where OSP beats P-DFS clearly"},
        {"7-7", "an inefficient P-DFS exploration", 1000, "the problem of fig. 7-6"},
        {"7-8", "an efficient P-DFS exploration", 1000, "first 10x10 problem where P-DFS beats OSP clearly"},
        {"7-9", "an inefficient OSP exploration", 1000, "the problem of fig. 7-8"},
        {"7-10", "OSP vs P-DFS, 10x10 grid", 1000, "1000 find-goal problems, 10x10, random cut edges"},
        {"7-11", "OSP vs P-DFS, 20x20 grid", 1000, "1000 find-goal problems, 20x20, random cut edges"},
        {"7-12", "OSP vs P-DFS, 30x30 grid", 1000, "1000 find-goal problems, 30x30, random cut edges"},
        {"7-15", "OSP vs P-DFS, small obstacles", 1000, "1000 find-goal problems, 20x20, each obstacle cuts one edge"},
        {"7-16", "OSP vs P-DFS, big obstacles", 1000, "1000 find-goal problems, 20x20, blocked rectangles"},
        {"7-17", "OSP vs P-DFS against the density of feasible paths", 1000,
         "1000 find-goal problems, 20x20, random cut edges; density = R_opt / R_act"},
        {"7-18", "coverage, OSP vs P-DFS, 10x10", 1000, "1000 cover-goal problems, 10x10, random cut edges"},
        {"7-19", "coverage, OSP vs P-DFS, 20x20", 1000, "1000 cover-goal problems, 20x20, random cut edges"},
        {"7-20", "coverage, OSP vs P-DFS, 30x30", 1000, "1000 cover-goal problems, 30x30, random cut edges"},
        {"7-21", "coverage, OSP vs P-DFS forgetting its tree at each goal", 1000,
         "1000 cover-goal problems, 20x20, random cut edges"},
        {"7-22", "2-link arm find-goal, OSP vs P-DFS", 1000,
         "1000 find-goal problems on the 2-link arm's sheet graph, random disc obstacles"},
        {"7-23", "2-link arm coverage, OSP vs P-DFS", 1000,
         "1000 cover-goal problems on the 2-link arm's sheet graph, random disc obstacles"},
    };
    return all;
}

const FigureInfo* findFigure(const std::string& id) {
    for (const FigureInfo& f : figureCatalogue())
        if (f.id == id) return &f;
    return nullptr;
}

std::vector<FigureResult> runFigures(const std::vector<std::string>& ids, const RunConfig& config) {
    std::string known;
    for (const FigureInfo& f : figureCatalogue()) known += (known.empty() ? "" : ", ") + f.id;
    for (const std::string& id : ids)
        if (!findFigure(id)) throw InputError("--figure \"" + id + "\": unknown figure; known figures: " + known);
    if (config.trials && *config.trials == 0) throw std::invalid_argument("runFigures: trials must be >= 1");
    const auto wanted = [&](const std::string& id) {
        return ids.empty() || std::find(ids.begin(), ids.end(), id) != ids.end();
    };
    std::vector<FigureResult> out;
    for (const ExperimentEntry& e : experiments()) {
        if (std::none_of(e.figures.begin(), e.figures.end(), wanted)) continue;
        for (FigureResult& r : e.run(config))
            if (wanted(r.info.id)) out.push_back(std::move(r));
    }
    return out;
}

}  // namespace sensorplan::eval
