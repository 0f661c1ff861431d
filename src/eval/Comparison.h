#pragma once
// Private to sensorplan_eval: two algorithms compared on the same problems -- the per-problem
// outcome, the result rows every comparison figure shows, and its per-problem scatter plot.
#include <cstdint>
#include <string>
#include <vector>

#include "sensorplan/eval/Experiments.h"
#include "sensorplan/eval/GridWorlds.h"
#include "sensorplan/search/SearchResult.h"

namespace sensorplan::eval::detail {

/// One problem solved by algorithm A and algorithm B.
struct PairOutcome {
    double a = 0, b = 0;              // moves
    double failedA = 0, failedB = 0;  // failed attempts
    double extra = 0;                 // figure-specific (density of feasible paths)
    bool incomplete = false;          // coverage: some reachable vertex left unvisited
    double rejected = 0;              // find-goal: draws thrown away
};

/// The moves and failed attempts of @p a (as A) and @p b (as B).
PairOutcome pairOutcome(const SearchResult& a, const SearchResult& b);

/// How the headline difference is normalised.
enum class Normalise {
    ByA,        ///< (mean B - mean A) / mean A: how much more B moves than A (A = OSP)
    SavingByB,  ///< (mean B - mean A) / mean B: the share of B's moves that A saves (B = DFS)
};

/// The row a comparison adds for its kind of problem.
enum class ExtraRow {
    DrawsRejected,   ///< find-goal: whole problems redrawn (goal unreachable or at the start)
    IncompleteRuns,  ///< coverage: runs that left a reachable vertex unvisited
    None,            ///< a reference comparison on problems already counted
};

struct Comparison {
    std::string figure, thesis, nameA, nameB, problems;
    /// The headline's normalisation. Every figure uses ByA, the better algorithm's moves (the
    /// thesis's "OSP performs 5% better than P-DFS" of 7-10 .. 7-23 read the same way in 7-3, 7-4).
    Normalise normalise = Normalise::ByA;
    ExtraRow extra = ExtraRow::DrawsRejected;
    /// Adds the other normalisation (SavingByB: the share of B's moves A saves) as an alternative
    /// row with its standard error (figs. 7-3, 7-4, where the thesis's phrase allows both).
    bool savingRow = false;
};

/// 100 (meanB - meanA) / base, base by @p n; 0 for base 0.
double difference(double meanA, double meanB, Normalise n);

/// The rows of a comparison: headline difference, its standard error, attempts, per-problem mean,
/// both means, the share where B did better, and @p c's extra row.
std::vector<ResultRow> comparisonRows(const Comparison& c, const std::vector<PairOutcome>& outcomes);

/// The headline statistic of @p c on @p outcomes with one guessed setting changed: quantity
/// "sensitivity, SETTING: HEADLINE", the thesis's value, the standard error; @p problems describes
/// the changed problems.
ResultRow sensitivityRow(const Comparison& c, const std::vector<PairOutcome>& outcomes, const std::string& setting,
                         const std::string& problems);

/// The per-problem scatter (A moves against B moves, y = x drawn) of a comparison figure.
FigurePicture scatterPicture(const FigureInfo& info, const Comparison& c, const std::vector<PairOutcome>& outcomes,
                             const std::vector<ResultRow>& rows, std::uint64_t seed);

/// One find-goal problem solved by OSP (a) and P-DFS (b).
PairOutcome ospVsPdfs(const GridFindProblem& p);

}  // namespace sensorplan::eval::detail
