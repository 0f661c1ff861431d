// The ch. 7 experiment engine: catalogue, row fields, --trials, determinism per seed and thread count.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>

#include "common/ScratchDir.h"
#include "common/ThesisTable.h"
#include "sensorplan/eval/Experiments.h"
#include "sensorplan/eval/GridWorlds.h"
#include "sensorplan/eval/Parallel.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan::eval {
namespace {

RunConfig small(std::size_t trials, std::uint64_t seed = 1, unsigned threads = 2) {
    RunConfig c;
    c.trials = trials;
    c.seed = seed;
    c.threads = threads;
    return c;
}

TEST(Experiments, CatalogueHoldsEveryFigureOfTheBrief) {
    for (const char* id : {"7-1", "7-2", "7-3", "7-4", "7-10", "7-11", "7-12", "7-15", "7-16", "7-17", "7-18", "7-19",
                           "7-20", "7-21", "7-22", "7-23"}) {
        const FigureInfo* f = findFigure(id);
        ASSERT_NE(f, nullptr) << id;
        EXPECT_EQ(f->trials, std::string(id) == "7-3" || std::string(id) == "7-4" ? 750u : 1000u) << id;
        EXPECT_FALSE(f->title.empty());
    }
    EXPECT_EQ(findFigure("7-5"), nullptr);
}

// An unknown id is the caller's mistake (the CLI looks --figure up with findFigure first): a
// std::invalid_argument naming it, before any experiment runs.
TEST(Experiments, UnknownFigureThrowsNamingIt) {
    try {
        runFigures({"7-11", "7-99"}, small(2));
        FAIL() << "no throw";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("7-99"), std::string::npos) << e.what();
    }
    EXPECT_THROW(runFigures({"7-11"}, small(0)), std::invalid_argument);
}

// Every figure, 3 trials each: every row has its fields, the headline rows carry the thesis value.
TEST(Experiments, EveryFigureGivesCompleteRows) {
    std::atomic<std::size_t> progressCalls{0};
    RunConfig config = small(3);
    config.progress = [&](const std::string& figure, std::size_t done, std::size_t total) {
        EXPECT_FALSE(figure.empty());
        EXPECT_LE(done, total);
        ++progressCalls;
    };
    const std::vector<FigureResult> results = runFigures({}, config);
    ASSERT_EQ(results.size(), figureCatalogue().size());
    EXPECT_GT(progressCalls.load(), 0u);
    for (std::size_t i = 0; i < results.size(); ++i) {
        const FigureResult& r = results[i];
        EXPECT_EQ(r.info.id, figureCatalogue()[i].id);
        ASSERT_FALSE(r.rows.empty()) << r.info.id;
        for (const ResultRow& row : r.rows) {
            EXPECT_EQ(row.figure, r.info.id);
            EXPECT_FALSE(row.quantity.empty()) << r.info.id;
            EXPECT_FALSE(row.definition.empty()) << r.info.id << " " << row.quantity;
            EXPECT_GT(row.trials, 0u) << r.info.id << " " << row.quantity;
            EXPECT_TRUE(std::isfinite(row.measured)) << r.info.id << " " << row.quantity;
            EXPECT_FALSE(formatMeasured(row).empty());
        }
    }
    const auto headline = [&](const std::string& id) {
        for (const FigureResult& r : results)
            if (r.info.id == id) return r.rows.front();
        return ResultRow{};
    };
    // The thesis values the rows carry are those docs/RESULTS.md records (an independent copy):
    // a plain value exactly (a row may add a gloss: "~1 (about the same)"), a range
    // ("~20x -> ~200x") as one of its ends.
    const auto thesis = testing::thesisTable();
    std::size_t compared = 0;
    for (const FigureResult& r : results) {
        const std::string& value = r.rows.front().thesis;
        if (value.empty()) continue;
        ASSERT_TRUE(thesis.count(r.info.id)) << r.info.id << " (thesis " << value << ") is not in docs/RESULTS.md";
        const std::string& documented = thesis.at(r.info.id);
        if (documented.find(' ') == std::string::npos) {
            EXPECT_TRUE(value == documented || value.rfind(documented + " (", 0) == 0)
                << r.info.id << ": " << value << " vs " << documented;
        } else {
            EXPECT_NE(documented.find(value), std::string::npos) << r.info.id << ": " << value << " vs " << documented;
        }
        ++compared;
    }
    EXPECT_GE(compared, 10u);
    for (const char* id : {"7-11", "7-19", "7-22", "7-23"}) EXPECT_FALSE(headline(id).thesis.empty()) << id;
    EXPECT_EQ(headline("7-11").unit, "%");
    EXPECT_NE(headline("7-11").definition.find("failed attempts"), std::string::npos);
    EXPECT_NE(headline("7-11").definition.find("reachable"), std::string::npos);
}

TEST(Experiments, TrialsOptionIsRespected) {
    const std::vector<FigureResult> r = runFigures({"7-11", "7-1"}, small(7));
    ASSERT_EQ(r.size(), 2u);  // catalogue order, whatever the order asked
    EXPECT_EQ(r[0].info.id, "7-1");
    EXPECT_EQ(r[1].info.id, "7-11");
    for (const FigureResult& f : r)
        for (const ResultRow& row : f.rows)
            if (row.quantity.rfind("mean of per-problem", 0) != 0 &&
                row.quantity.find("differently") == std::string::npos) {
                EXPECT_EQ(row.trials, 7u) << f.info.id << " " << row.quantity;
            }
}

std::vector<double> measured(const std::vector<FigureResult>& results) {
    std::vector<double> v;
    for (const FigureResult& r : results)
        for (const ResultRow& row : r.rows) v.push_back(row.measured);
    return v;
}

TEST(Experiments, SameSeedSameNumbersWhateverTheThreads) {
    const std::vector<std::string> ids{"7-3", "7-11", "7-16", "7-17", "7-19", "7-21", "7-22"};
    const auto one = measured(runFigures(ids, small(12, 42, 1)));
    const auto two = measured(runFigures(ids, small(12, 42, 2)));
    const auto four = measured(runFigures(ids, small(12, 42, 4)));
    EXPECT_EQ(one, two);
    EXPECT_EQ(one, four);
    // Another seed draws other problems (the row count may differ: 7-17 lists only non-empty bins).
    const auto headlines = [](const std::vector<FigureResult>& results) {
        std::vector<double> v;
        for (const FigureResult& r : results) v.push_back(r.rows.front().measured);
        return v;
    };
    EXPECT_NE(headlines(runFigures(ids, small(12, 43, 2))), headlines(runFigures(ids, small(12, 42, 2))));
}

TEST(Experiments, MarkingRowsAreConsistent) {
    const std::vector<FigureResult> r = runFigures({"7-1", "7-2"}, small(4));
    ASSERT_EQ(r.size(), 2u);
    for (const ResultRow& row : r[0].rows) {
        if (row.quantity.find("differently") != std::string::npos) {
            EXPECT_EQ(row.measured, 0.0) << "scratch and incremental marks must agree";
        } else {
            EXPECT_GE(row.measured, 1.0) << row.quantity << ": incremental marking never marks more";
        }
    }
    // Its thesis values (~20x at 100 vertices, ~200x at 3600) are the ends of docs/RESULTS.md's range.
    const auto thesis = testing::thesisTable();
    ASSERT_TRUE(thesis.count("7-1"));
    EXPECT_FALSE(r[0].rows.front().thesis.empty());
    for (const ResultRow& row : r[0].rows) {
        if (!row.thesis.empty()) {
            EXPECT_NE(thesis.at("7-1").find(row.thesis), std::string::npos) << row.quantity;
        }
    }
}

/// The row of @p results named @p quantity in figure @p figure; fails the test when there is none.
const ResultRow& row(const std::vector<FigureResult>& results, const std::string& figure, const std::string& quantity) {
    for (const FigureResult& r : results)
        for (const ResultRow& x : r.rows)
            if (x.figure == figure && x.quantity == quantity) return x;
    ADD_FAILURE() << figure << ": no row \"" << quantity << "\"";
    static const ResultRow none;
    return none;
}

GTEST_TEST(Experiments, MarkingHeadlineIsTheMeanOfPerSearchFactors) {
    // Setup: fig. 7-1 with 6 trials; the same 6 problems of the 100-vertex set redrawn here from
    // their trial streams, each searched by OSP and P-DFS with both markings. Expect: the headline
    // is the mean of the per-search factors scratch / incremental computed here, the ratio-of-totals
    // row is total / total, the two differ; the old P-DFS baseline (re-marking after failed moves)
    // never gives a smaller factor than the need-based one.
    const std::size_t n = 6;
    const std::vector<FigureResult> r = runFigures({"7-1"}, small(n));
    const Algorithm algorithms[2] = {Algorithm::Osp, Algorithm::Pdfs};
    const char* names[2] = {"OSP", "P-DFS"};
    for (int a = 0; a < 2; ++a) {
        double factors = 0, scratch = 0, incremental = 0;
        for (std::size_t k = 0; k < n; ++k) {
            Rng rng = Rng::forTrial(1, "marking-10", k);
            GridWorldSpec spec;
            spec.width = spec.height = 10;
            const GridFindProblem p = randomFindProblem(spec, rng);
            GoalSet goals;
            goals.addGoal(p.goal);
            double marks[2];
            for (const MarkingKind kind : {MarkingKind::Scratch, MarkingKind::Incremental}) {
                GridSensor sensor(p.world.grid);
                SearchOptions options;
                options.marking = kind;
                marks[kind == MarkingKind::Scratch ? 0 : 1] = static_cast<double>(
                    runSearch(algorithms[a], p.world.grid, sensor, Problem::findGoal(p.start, goals), options).marks);
            }
            factors += marks[0] / marks[1];
            scratch += marks[0];
            incremental += marks[1];
        }
        const std::string name = std::string(names[a]) + ", 100 vertices";
        const ResultRow& headline = row(r, "7-1", "marking reduction factor, " + name);
        const ResultRow& totals = row(r, "7-1", "marking reduction factor, ratio of totals, " + name);
        EXPECT_EQ(headline.role, RowRole::Headline);
        EXPECT_NEAR(headline.measured, factors / static_cast<double>(n), 1e-9) << name;
        EXPECT_NEAR(totals.measured, scratch / incremental, 1e-9) << name;
        EXPECT_NE(headline.measured, totals.measured) << name;
        ASSERT_TRUE(headline.standardError && totals.standardError);
        EXPECT_GT(*headline.standardError, 0.0);
    }
    for (int side : {10, 20, 30, 40, 60}) {
        const std::string size = std::to_string(side * side) + " vertices";
        const ResultRow& need = row(r, "7-1", "marking reduction factor, P-DFS, " + size);
        const ResultRow& old = row(r, "7-1",
                                   "sensitivity, P-DFS scratch baseline re-marking after failed moves too: marking "
                                   "reduction factor, P-DFS, " +
                                       size);
        EXPECT_EQ(old.role, RowRole::Sensitivity);
        EXPECT_GE(old.measured, need.measured) << size;
    }
}

GTEST_TEST(Experiments, PruningFiguresAreNormalisedByTheBetterAlgorithm) {
    // Setup: figs. 7-3, 7-4 with 40 problems. Expect: the headline is (mean DFS - mean other) /
    // mean other, from the figure's own mean rows, like 7-10 .. 7-23's (P-DFS - OSP) / OSP; the
    // share of DFS's moves saved is an alternative row, never larger (DFS >= the other on average).
    const std::vector<FigureResult> r = runFigures({"7-3", "7-4"}, small(40));
    for (const auto& [figure, other] : {std::pair<std::string, std::string>{"7-3", "P-DFS"}, {"7-4", "OSP"}}) {
        const double dfs = row(r, figure, "mean DFS moves").measured;
        const double m = row(r, figure, "mean " + other + " moves").measured;
        const ResultRow& headline = r[figure == "7-3" ? 0 : 1].rows.front();
        EXPECT_EQ(headline.quantity, "moves: DFS vs " + other + ", normalised by " + other);
        EXPECT_EQ(headline.role, RowRole::Headline);
        EXPECT_FALSE(headline.thesis.empty());
        EXPECT_NEAR(headline.measured, 100.0 * (dfs - m) / m, 1e-6);
        const ResultRow& saved = row(r, figure, "moves saved by " + other + " vs DFS");
        EXPECT_EQ(saved.role, RowRole::Alternative);
        EXPECT_NEAR(saved.measured, 100.0 * (dfs - m) / dfs, 1e-6);
        EXPECT_LE(saved.measured, headline.measured);
    }
}

GTEST_TEST(Experiments, StandardErrorIsPositiveAndShrinksWithTrials) {
    // Setup: fig. 7-18 (coverage, 10x10: every problem differs, so the per-problem differences are
    // not heavy-tailed as find-goal's are) at 8 and at 128 trials (16x: the standard error should
    // fall about 4x); fig. 7-10 at 20 trials. Expect: the headline's standard error is positive
    // and smaller at 128 trials; every sensitivity row has the figure's trial count, a standard
    // error and the thesis's value.
    const ResultRow a = runFigures({"7-18"}, small(8))[0].rows.front();
    const ResultRow b = runFigures({"7-18"}, small(128))[0].rows.front();
    ASSERT_TRUE(a.standardError && b.standardError);
    EXPECT_GT(*b.standardError, 0.0);
    EXPECT_LT(*b.standardError, *a.standardError);
    const std::vector<FigureResult> find = runFigures({"7-10"}, small(20));
    std::size_t sensitivities = 0;
    for (const ResultRow& x : find[0].rows)
        if (x.role == RowRole::Sensitivity) {
            ++sensitivities;
            EXPECT_EQ(x.trials, 20u) << x.quantity;
            EXPECT_TRUE(x.standardError) << x.quantity;
            EXPECT_EQ(x.thesis, find[0].rows.front().thesis) << x.quantity;
        }
    EXPECT_EQ(sensitivities, 2u);
}

GTEST_TEST(Experiments, EveryGuessedSettingHasItsSensitivityRow) {
    // Setup: the figures whose setting the thesis leaves open, 3 trials each. Expect: the closed
    // fraction's range for 7-3, 7-4, 7-10 .. 7-12 and 7-15, walls for 7-16's big obstacles, random tie-breaks for
    // coverage 7-18 .. 7-21, each as a sensitivity row of its figure.
    const std::vector<FigureResult> r =
        runFigures({"7-3", "7-4", "7-10", "7-11", "7-12", "7-15", "7-16", "7-18", "7-19", "7-20", "7-21"}, small(3));
    for (const auto& [figure, other] : {std::pair<std::string, std::string>{"7-3", "P-DFS"}, {"7-4", "OSP"}})
        for (const char* range : {"f ~ U[0, 0.1]", "f ~ U[0, 0.2]"})
            EXPECT_EQ(
                row(r, figure,
                    std::string("sensitivity, ") + range + ": moves: DFS vs " + other + ", normalised by " + other)
                    .role,
                RowRole::Sensitivity);
    for (const char* figure : {"7-10", "7-11", "7-12", "7-15"})
        for (const char* range : {"f ~ U[0, 0.1]", "f ~ U[0, 0.2]"})
            EXPECT_EQ(
                row(r, figure, std::string("sensitivity, ") + range + ": moves: P-DFS vs OSP (average difference)")
                    .role,
                RowRole::Sensitivity);
    for (const char* walls : {"walls of 2..4 cut edges", "walls of 5..8 cut edges"})
        EXPECT_EQ(
            row(r, "7-16", std::string("sensitivity, ") + walls + ": moves: P-DFS vs OSP (average difference)").role,
            RowRole::Sensitivity);
    for (const char* figure : {"7-18", "7-19", "7-20"})
        EXPECT_EQ(row(r, figure, "sensitivity, random tie-break order: moves: P-DFS vs OSP (average difference)").role,
                  RowRole::Sensitivity);
    EXPECT_EQ(
        row(r, "7-21", "sensitivity, random tie-break order: moves: P-DFS-forget vs OSP (average difference)").role,
        RowRole::Sensitivity);
}

GTEST_TEST(Experiments, IssueThirtyOneRowsAreThereWithTheirRoles) {
    // Setup: the figures issue 31 added rows to, 4 trials each. Expect: fig. 7-1's OSP
    // re-mark-before-every-attempt baseline (a sensitivity row per size, never below the headline:
    // it re-marks at least as often) and the medians (alternative rows), with the replay of the
    // scratch baseline agreeing with the scratch run in every search; 7-3/7-4's DFS baselines without
    // marks (sensitivity); the coverage figures' density, obstacle-model and gap rows, each naming
    // the command that makes it, and the gap's evidence rows within the optimum's bounds.
    const std::vector<FigureResult> r = runFigures({"7-1", "7-3", "7-4", "7-18", "7-19", "7-20"}, small(4));
    for (const char* size : {"100 vertices", "3600 vertices"}) {
        const ResultRow& every =
            row(r, "7-1",
                std::string("sensitivity, OSP scratch baseline re-marking before every attempt: marking reduction "
                            "factor, OSP, ") +
                    size);
        EXPECT_EQ(every.role, RowRole::Sensitivity);
        EXPECT_GE(every.measured, row(r, "7-1", std::string("marking reduction factor, OSP, ") + size).measured);
        for (const char* name : {"OSP", "P-DFS"})
            EXPECT_EQ(row(r, "7-1",
                          std::string("marking reduction factor, median of per-search factors, ") + name + ", " + size)
                          .role,
                      RowRole::Alternative);
    }
    EXPECT_EQ(
        row(r, "7-1", "runs where OSP's replayed scratch baseline marks differently from its scratch run").measured,
        0.0);
    for (const auto& [figure, other] : {std::pair<std::string, std::string>{"7-3", "P-DFS"}, {"7-4", "OSP"}})
        for (const char* order :
             {"DFS without the mark heuristic, graph order", "DFS without the mark heuristic, random order",
              "DFS trying the neighbour nearest the goal first (Manhattan distance, no marks)"}) {
            const ResultRow& x =
                row(r, figure,
                    std::string("sensitivity, ") + order + ": moves: DFS vs " + other + ", normalised by " + other);
            EXPECT_EQ(x.role, RowRole::Sensitivity);
            EXPECT_NE(x.definition.find("sensorplan reproduce --figure 7-3"), std::string::npos) << x.quantity;
        }
    const std::string head = ": moves: P-DFS vs OSP (average difference)";
    for (const char* figure : {"7-18", "7-19", "7-20"}) {
        for (const char* setting :
             {"f ~ U[0, 0.1]", "f ~ U[0, 0.2]", "f ~ U[0, 0.6]",
              "big obstacles (blocked rectangles of 2..4 x 2..4 cells, as fig. 7-16)", "walls of 2..4 cut edges",
              "start in a corner", "random tie-break order, cleaning moves only"}) {
            const ResultRow& x = row(r, figure, std::string("sensitivity, ") + setting + head);
            EXPECT_EQ(x.role, RowRole::Sensitivity) << figure << " " << setting;
            EXPECT_EQ(x.trials, 4u);
            EXPECT_NE(x.definition.find(std::string("sensorplan reproduce --figure ") + figure), std::string::npos);
        }
        EXPECT_EQ(row(r, figure, "coverage-gap candidate, cleaning moves only" + head).role, RowRole::Alternative);
        // The optimum's bounds: no run covers N cells in fewer than N - 1 moves, and P-DFS walks each
        // tree edge at most twice (ch. 5.5 (e)).
        EXPECT_GE(row(r, figure, "coverage-gap evidence: mean OSP moves / mean (reachable cells - 1)").measured, 1.0);
        const double pdfs =
            row(r, figure, "coverage-gap evidence: mean P-DFS moves / mean (reachable cells - 1)").measured;
        EXPECT_GE(pdfs, 1.0);
        EXPECT_LE(pdfs, 2.0);
        EXPECT_EQ(
            row(r, figure, "coverage-gap candidate, normalised by the optimum: (P-DFS - OSP) / (reachable cells - 1)")
                .role,
            RowRole::Alternative);
        EXPECT_EQ(row(r, figure, "coverage-gap candidate, normalised by P-DFS: moves saved by OSP vs P-DFS").role,
                  RowRole::Alternative);
        EXPECT_EQ(row(r, figure,
                      "sensitivity, random tie-break order, cleaning moves only, normalised by P-DFS: moves saved by "
                      "OSP vs P-DFS")
                      .role,
                  RowRole::Sensitivity);
    }
}

TEST(Experiments, PicturesDraw) {
    const std::vector<FigureResult> r = runFigures({"7-11", "7-17", "7-6"}, small(5));
    const testing::ScratchDir dir("eval-pictures");
    std::set<std::string> names;
    for (const FigureResult& f : r)
        for (const FigurePicture& p : f.pictures) {
            names.insert(p.name);
            const auto path = (dir / (p.name + ".png")).string();
            p.draw(path);
            std::ifstream in(path, std::ios::binary);
            char sig[8] = {};
            in.read(sig, 8);
            EXPECT_EQ(std::string(sig + 1, 3), "PNG") << path;
        }
    EXPECT_TRUE(names.count("fig7-11"));
    EXPECT_TRUE(names.count("fig7-17"));
    EXPECT_TRUE(names.count("fig7-17-scatter"));
}

TEST(ParallelFor, RunsEveryIndexOnceAndRethrows) {
    std::vector<std::atomic<int>> hits(1000);
    std::size_t lastDone = 0;
    parallelFor(
        hits.size(), 3, [&](std::size_t i) { ++hits[i]; },
        [&](std::size_t done, std::size_t total) {
            EXPECT_EQ(total, 1000u);
            EXPECT_EQ(done, lastDone + 1);  // calls are serialised and in order
            lastDone = done;
        });
    for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
    EXPECT_EQ(lastDone, 1000u);
    EXPECT_THROW(parallelFor(100, 2,
                             [](std::size_t i) {
                                 if (i == 37) throw std::runtime_error("trial 37");
                             }),
                 std::runtime_error);
    parallelFor(0, 2, [](std::size_t) { FAIL(); });
}

}  // namespace
}  // namespace sensorplan::eval
