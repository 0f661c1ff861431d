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
#include "Trials.h"
#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan::eval::detail {

namespace {

/// One cover-goal problem: OSP against @p bAlgorithm, and (only for P-DFS-forget) OSP against
/// plain P-DFS for the reference row; and OSP against @p bAlgorithm with random tie-breaks (the
/// sensitivity row).
struct CoverOutcome {
    PairOutcome forget, plain, shuffled;
};

/// A grid whose neighbour lists (the agents' tie-break order, graph order east, south, west,
/// north in the headline) are each in one of the 24 orders, drawn per vertex: ties between equally
/// marked neighbours broken at random, the same way at every visit of the vertex. A table of
/// one order per vertex, so the markers' neighbour scans stay cheap (ShuffledGraph seeds a
/// generator per scan).
class RandomOrderGrid : public Graph {
  public:
    RandomOrderGrid(const GridGraph& grid, Rng& rng) : grid_(grid), order_(grid.idBound()) {
        for (auto& o : order_) o = static_cast<unsigned char>(rng.below(24));
    }
    void neighbors(VertexId v, std::vector<VertexId>& out) const override {
        grid_.neighbors(v, out);
        // The order-th permutation in the factorial number system.
        unsigned code = order_[v];
        for (std::size_t i = 0; i + 1 < out.size(); ++i) {
            const std::size_t left = out.size() - i;
            std::swap(out[i], out[i + code % left]);
            code /= static_cast<unsigned>(left);
        }
    }
    std::uint64_t idBound() const override { return grid_.idBound(); }
    std::optional<std::uint64_t> vertexCount() const override { return grid_.vertexCount(); }
    bool isVertex(VertexId v) const override { return grid_.isVertex(v); }
    void vertices(std::vector<VertexId>& out) const override { grid_.vertices(out); }
    std::uint64_t distanceLowerBound(VertexId a, VertexId b) const override { return grid_.distanceLowerBound(a, b); }
    std::string describe(VertexId v) const override { return grid_.describe(v); }

  private:
    const GridGraph& grid_;
    std::vector<unsigned char> order_;
};

CoverOutcome coverTrial(const GridCoverProblem& p, Algorithm bAlgorithm, Rng& rng) {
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
    const RandomOrderGrid shuffled(p.world.grid, rng);
    GridSensor sensor(p.world.grid);
    const SearchResult ospR = runSearch(Algorithm::Osp, shuffled, sensor, problem);
    const SearchResult bR = runSearch(bAlgorithm, shuffled, sensor, problem);
    o.shuffled = pairOutcome(ospR, bR);
    o.shuffled.incomplete = ospR.covered != reachable || bR.covered != reachable;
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
    std::vector<PairOutcome> pairs, plain, shuffled;
    for (const CoverOutcome& o : outcomes) {
        pairs.push_back(o.forget);
        plain.push_back(o.plain);
        shuffled.push_back(o.shuffled);
    }
    const std::string nameB = forget ? "P-DFS-forget" : "P-DFS";
    const std::string problems =
        coverText(spec) + (forget ? ". P-DFS-forget: P-DFS that forgets its visited tree (restarts the tree at the "
                                    "current vertex) each time it reaches a goal"
                                  : "");
    const Comparison c{id, info.thesisValue(), "OSP", nameB, problems, Normalise::ByA, ExtraRow::IncompleteRuns};
    FigureResult r{info, comparisonRows(c, pairs), {}, 0};
    if (forget) r.rows.push_back(referenceRow(id, plain));
    r.rows.push_back(sensitivityRow(c, shuffled, "random tie-break order",
                                    "the figure's problems; ties between equally marked neighbours broken at random: "
                                    "each vertex lists its neighbours in one of the 24 orders, drawn per vertex "
                                    "(the headline: graph order x + 1, y + 1, x - 1, y - 1, i.e. east, south, west, "
                                    "north with north = y - 1)"));
    r.pictures.push_back(scatterPicture(info, c, pairs, r.rows, config.seed));
    r.seconds = since(t0);
    return r;
}

}  // namespace sensorplan::eval::detail
