// Figs. 7-3, 7-4: P-DFS and OSP against DFS without pruning (ch. 7.3), on the same problems.
#include <algorithm>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "Comparison.h"
#include "ExperimentList.h"
#include "ProblemText.h"
#include "RandomOrderGrid.h"
#include "Trials.h"

namespace sensorplan::eval::detail {

namespace {

/// DFS without the marks (7-3/7-4's sensitivity rows): from the current vertex it tries the
/// unvisited neighbours in @p order's order (graph order, one random order per vertex, or nearest to
/// the goal by Manhattan distance first),
/// each at most once from there, enters the first it can reach, and backs up along its tree when
/// none is left; it stops on the goal. Moves = successful traversals, back-steps included.
SearchResult plainDfs(const std::function<void(VertexId, std::vector<VertexId>&)>& order, const GridGraph& truth,
                      VertexId start, VertexId goal) {
    SearchResult r;
    std::vector<char> visited(truth.idBound(), 0);
    std::vector<std::size_t> tried(truth.idBound(), 0);  // neighbours of each vertex tried so far
    std::vector<VertexId> stack{start}, next;
    visited[start] = 1;
    while (!stack.empty()) {
        const VertexId v = stack.back();
        if (v == goal) {
            r.reached = true;
            break;
        }
        order(v, next);
        bool entered = false;
        while (!entered && tried[v] < next.size()) {
            const VertexId w = next[tried[v]++];
            if (visited[w]) continue;
            if (truth.passable(v, w)) {
                visited[w] = 1;
                stack.push_back(w);
                entered = true;
            } else {
                ++r.failedMoves;
            }
        }
        if (entered) {
            ++r.moves;
            continue;
        }
        stack.pop_back();
        if (!stack.empty()) ++r.moves;  // the back-step
    }
    return r;
}

const char* const kPlainDfsText =
    "the figure's problems; the DFS baseline without the mark heuristic: among unvisited neighbours it tries ";

}  // namespace

std::vector<FigureResult> dfsExperiment(const RunConfig& config) {
    const auto t0 = Clock::now();
    const FigureInfo& f3 = *findFigure("7-3");
    const FigureInfo& f4 = *findFigure("7-4");
    const std::size_t n = trialsOf(f3, config);
    const GridWorldSpec spec;
    struct Outcome {
        PairOutcome pdfs, osp;  // a = P-DFS or OSP, b = DFS
        // b = DFS without the mark heuristic, in graph order and in random order
        PairOutcome pdfsGraphOrder, ospGraphOrder, pdfsRandomOrder, ospRandomOrder;
        PairOutcome pdfsNearest, ospNearest;  // b = DFS trying the neighbour nearest the goal first
    };
    /// n problems of @p worlds, each solved by P-DFS, OSP and DFS: (P-DFS vs DFS, OSP vs DFS).
    const auto draw = [&](const GridWorldSpec& worlds, const std::string& stream) {
        const auto outcomes = runTrials<Outcome>("7-3/7-4", n, config, [&](std::size_t i) {
            Rng rng = Rng::forTrial(config.seed, stream, i);
            const GridFindProblem p = randomFindProblem(worlds, rng);
            const Problem problem = findGoalProblem(p.start, p.goal);
            const SearchResult osp = searchGrid(Algorithm::Osp, p.world.grid, problem);
            const SearchResult pdfs = searchGrid(Algorithm::Pdfs, p.world.grid, problem);
            const SearchResult dfs = searchGrid(Algorithm::Dfs, p.world.grid, problem);
            const GridGraph& g = p.world.grid;
            const SearchResult graphOrder =
                plainDfs([&g](VertexId v, std::vector<VertexId>& out) { g.neighbors(v, out); }, g, p.start, p.goal);
            const RandomOrderGrid shuffled(g, rng);
            const SearchResult randomOrder =
                plainDfs([&shuffled](VertexId v, std::vector<VertexId>& out) { shuffled.neighbors(v, out); }, g,
                         p.start, p.goal);
            const VertexId goal = p.goal;
            const SearchResult nearest = plainDfs(
                [&g, goal](VertexId v, std::vector<VertexId>& out) {
                    g.neighbors(v, out);
                    std::stable_sort(out.begin(), out.end(), [&g, goal](VertexId a, VertexId b) {
                        return g.manhattan(a, goal) < g.manhattan(b, goal);
                    });
                },
                g, p.start, p.goal);
            Outcome o{pairOutcome(pdfs, dfs),       pairOutcome(osp, dfs),          pairOutcome(pdfs, graphOrder),
                      pairOutcome(osp, graphOrder), pairOutcome(pdfs, randomOrder), pairOutcome(osp, randomOrder),
                      pairOutcome(pdfs, nearest),   pairOutcome(osp, nearest)};
            o.pdfs.rejected = o.osp.rejected = static_cast<double>(p.rejectedDraws);
            return o;
        });
        return outcomes;
    };
    const auto pick = [](const std::vector<Outcome>& outcomes, PairOutcome Outcome::*field) {
        std::vector<PairOutcome> out;
        for (const Outcome& o : outcomes) out.push_back(o.*field);
        return out;
    };
    const std::vector<Outcome> drawn = draw(spec, "dfs");
    const std::vector<PairOutcome> pdfs = pick(drawn, &Outcome::pdfs), osp = pick(drawn, &Outcome::osp);
    // Normalised by the better algorithm, as 7-10 .. 7-23 are ("P-DFS performs about 40% better than
    // DFS" read like "OSP performs about 5% better than P-DFS"); the share of DFS's moves saved is
    // the alternative row (docs/RESULTS.md, "What difference means here").
    const Comparison c3{"7-3",          f3.thesisValue(),        "P-DFS", "DFS", findText(spec),
                        Normalise::ByA, ExtraRow::DrawsRejected, true};
    const Comparison c4{"7-4",          f4.thesisValue(),        "OSP", "DFS", findText(spec),
                        Normalise::ByA, ExtraRow::DrawsRejected, true};
    FigureResult r3{f3, comparisonRows(c3, pdfs), {}, 0}, r4{f4, comparisonRows(c4, osp), {}, 0};
    // The thesis's "various densities" of cut edges, guessed as f ~ U[0, 0.4]: the same rows for
    // sparser worlds.
    for (const double top : {0.1, 0.2}) {
        GridWorldSpec sparse = spec;
        sparse.maxClosedFraction = top;
        const std::string setting = top == 0.1 ? "f ~ U[0, 0.1]" : "f ~ U[0, 0.2]";
        const std::vector<Outcome> sparseDrawn = draw(sparse, "dfs " + setting);
        r3.rows.push_back(sensitivityRow(c3, pick(sparseDrawn, &Outcome::pdfs), setting, findText(sparse)));
        r4.rows.push_back(sensitivityRow(c4, pick(sparseDrawn, &Outcome::osp), setting, findText(sparse)));
    }
    // Issue 31: the baseline DFS keeps P-DFS's neighbour heuristic (lowest mark first); the thesis's
    // "DFS without pruning" may have had none.
    const std::string command = " Command: sensorplan reproduce --figure 7-3 --figure 7-4.";
    const std::string graphOrder = "DFS without the mark heuristic, graph order";
    const std::string randomOrder = "DFS without the mark heuristic, random order";
    const std::string graphText = std::string(kPlainDfsText) +
                                  "them in graph order (x + 1, y + 1, x - 1, y - 1), each once from a vertex, and "
                                  "backs up when none is left." +
                                  command;
    const std::string randomText = std::string(kPlainDfsText) +
                                   "them in one of the 24 orders, drawn per vertex, each once from a vertex, and "
                                   "backs up when none is left." +
                                   command;
    r3.rows.push_back(sensitivityRow(c3, pick(drawn, &Outcome::pdfsGraphOrder), graphOrder, graphText));
    r3.rows.push_back(sensitivityRow(c3, pick(drawn, &Outcome::pdfsRandomOrder), randomOrder, randomText));
    r4.rows.push_back(sensitivityRow(c4, pick(drawn, &Outcome::ospGraphOrder), graphOrder, graphText));
    r4.rows.push_back(sensitivityRow(c4, pick(drawn, &Outcome::ospRandomOrder), randomOrder, randomText));
    const std::string nearest = "DFS trying the neighbour nearest the goal first (Manhattan distance, no marks)";
    const std::string nearestText = std::string(kPlainDfsText) +
                                    "first the one with the least Manhattan distance to the goal (a static "
                                    "heuristic that learns nothing from the obstacles met), ties in graph order, "
                                    "each once from a vertex, and backs up when none is left." +
                                    command;
    r3.rows.push_back(sensitivityRow(c3, pick(drawn, &Outcome::pdfsNearest), nearest, nearestText));
    r4.rows.push_back(sensitivityRow(c4, pick(drawn, &Outcome::ospNearest), nearest, nearestText));
    r3.pictures.push_back(scatterPicture(f3, c3, pdfs, r3.rows, config.seed));
    r4.pictures.push_back(scatterPicture(f4, c4, osp, r4.rows, config.seed));
    r3.seconds = r4.seconds = since(t0) / 2;
    return {r3, r4};
}

}  // namespace sensorplan::eval::detail
