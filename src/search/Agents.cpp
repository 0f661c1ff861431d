#include "sensorplan/search/Agents.h"

#include <optional>
#include <stdexcept>
#include <vector>

#include "sensorplan/search/DStarLite.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/detail/AgentRun.h"

namespace sensorplan {
namespace {

/// The agents' shared run state (detail/AgentRun.h), made with the marker of the agent's policy.
using Run = detail::AgentRun;

/// P-DFS's back-search target (ch. 5.5): the trunk entry nearest the top (the top excluded) with a
/// marked neighbour, as its index; nothing when no entry below the top has one.
std::optional<std::size_t> markedTrunkEntry(Run& run) {
    const Knowledge& knowledge = run.knowledge();
    VertexId at = knowledge.trunkTop();
    for (std::size_t i = knowledge.trunkSize() - 1; i-- > 0;) {
        at = knowledge.trunkBelow(i + 1, at);
        if (run.marker().lowestNeighbor(at)) return i;
    }
    return std::nullopt;
}

/// The root of P-DFS's tree (its trunk's first entry): where its exhaustion proves no goal left
/// reachable from.
VertexId treeRoot(Run& run) {
    const Knowledge& knowledge = run.knowledge();
    VertexId at = knowledge.trunkTop();
    for (std::size_t i = knowledge.trunkSize() - 1; i > 0; --i) at = knowledge.trunkBelow(i, at);
    return at;
}

/// P-DFS's back-search (ch. 5.5): walk back along the trunk to the first visited vertex with a
/// marked neighbour. @return false when no trunk vertex has one.
bool backtrackToMarked(Run& run) {
    const std::optional<std::size_t> target = markedTrunkEntry(run);
    if (!target) return false;
    const Knowledge& knowledge = run.knowledge();
    while (knowledge.trunkSize() - 1 > *target) {
        const VertexId parent = knowledge.trunkBelow(knowledge.trunkSize() - 1, knowledge.trunkTop());
        if (!run.tryMove(parent)) throw std::logic_error("P-DFS: a back-step along an open tree edge failed");
        run.knowledge().treeBackstep();
    }
    return true;
}

/// P-DFS's back-search on directed knowledge (a forward-only car: no tree edge is known valid
/// child -> parent): the same trunk entry as backtrackToMarked(), reached by the shortest route
/// over edges verified in the direction travelled (Knowledge::shortestOpenPath()); where none is
/// known, the run starts again at the root (AgentRun::restartAt()) and drives the trunk's edges,
/// each verified parent -> child. The trunk is popped to that entry as by the back-steps, so the
/// tree, its pruning and the proof of exhaustion are the thesis's; the bound of 2(N-1) traversals
/// is not (a restart drives the trunk again). @return false when no trunk vertex has a marked
/// neighbour.
bool backUpDirected(Run& run) {
    const std::optional<std::size_t> target = markedTrunkEntry(run);
    if (!target) return false;
    const Knowledge& knowledge = run.knowledge();
    while (knowledge.trunkSize() - 1 > *target) run.knowledge().treeBackstep();
    std::vector<VertexId> route = knowledge.shortestOpenPath(run.current(), knowledge.trunkTop());
    if (route.empty()) {
        route = knowledge.trunkCopy();
        run.restartAt(route.front());
    }
    for (std::size_t i = 1; i < route.size(); ++i)
        if (!run.tryMove(route[i])) throw std::logic_error("P-DFS: a move along a verified edge failed");
    return true;
}

/// What P-DFS does with its visited tree when it reaches a goal of a cover-goal problem.
enum class TreeAtGoal { Keep, Forget };

SearchResult pdfs(const Graph& graph, Sensor& sensor, Problem problem, const SearchOptions& options,
                  TreeAtGoal atGoal) {
    Run run(graph, sensor, std::move(problem), options, MarkPolicy::UnvisitedOnly);
    run.knowledge().resetTree(run.current());
    run.marker().reset();
    if (run.arrived()) return run.finish();
    try {  // in this frame, not a guard function: an arm move reaches FCL 8 frames from main
        while (!run.shouldStop()) {
            const auto next = run.marker().lowestNeighbor(run.current());
            if (next && run.gaveUpOverDetour(*next)) continue;
            if (next) {
                const VertexId from = run.current();
                if (!run.tryMove(next->vertex)) continue;  // ch. 5.5 (b): a closed edge needs no remarking
                run.knowledge().treeEnter(run.current(), from);
                run.marker().onTreeEntered(run.current());
                const bool goal = run.goals().isGoal(run.current());
                if (run.arrived()) break;
                if (goal && atGoal == TreeAtGoal::Forget) {
                    run.knowledge().resetTree(run.current());
                    run.marker().reset();
                }
            } else if (!(run.knowledge().directed() ? backUpDirected(run) : backtrackToMarked(run))) {
                if (run.goesOnPastDeadEnd(true)) continue;
                run.exhausted(treeRoot(run));
                break;
            }
        }
    } catch (const SearchInterrupted&) {
        run.interrupted();
    }
    return run.finish();
}

}  // namespace

SearchResult runOsp(const Graph& graph, Sensor& sensor, Problem problem, const SearchOptions& options) {
    Run run(graph, sensor, std::move(problem), options, MarkPolicy::AllVertices);
    if (run.arrived()) return run.finish();
    try {  // in this frame, not a guard function: an arm move reaches FCL 8 frames from main
        while (!run.shouldStop()) {
            const auto next = run.marker().lowestNeighbor(run.current());
            if (!next) {
                if (run.goesOnPastDeadEnd(false)) continue;
                run.exhausted(run.current());
                break;
            }
            if (run.gaveUpOverDetour(*next)) continue;
            if (run.tryMove(next->vertex) && run.arrived()) break;
        }
    } catch (const SearchInterrupted&) {
        run.interrupted();
    }
    return run.finish();
}

SearchResult runPdfs(const Graph& graph, Sensor& sensor, Problem problem, const SearchOptions& options) {
    return pdfs(graph, sensor, std::move(problem), options, TreeAtGoal::Keep);
}

SearchResult runDfs(const Graph& graph, Sensor& sensor, Problem problem, const SearchOptions& options) {
    Run run(graph, sensor, std::move(problem), options, MarkPolicy::UnvisitedOnly);
    run.knowledge().resetTree(run.current());
    run.marker().reset();
    if (run.arrived()) return run.finish();
    std::vector<VertexId> nbrs;
    try {  // in this frame, not a guard function: an arm move reaches FCL 8 frames from main
        while (!run.shouldStop()) {
            VertexId target = kNoVertex;
            if (const auto next = run.marker().lowestNeighbor(run.current())) {
                target = next->vertex;
            } else {
                // No marked neighbour: P-DFS would prune here; DFS goes on into any unvisited branch.
                run.knowledge().liveNeighbors(run.current(), nbrs);
                for (VertexId w : nbrs)
                    if (!run.knowledge().inTree(w)) {
                        target = w;
                        break;
                    }
            }
            if (target != kNoVertex) {
                const VertexId from = run.current();
                if (!run.tryMove(target)) continue;
                run.knowledge().treeEnter(run.current(), from);
                run.marker().onTreeEntered(run.current());
                if (run.arrived()) break;
            } else if (run.knowledge().trunkSize() > 1) {
                const Knowledge& k = run.knowledge();
                if (!run.tryMove(k.trunkBelow(k.trunkSize() - 1, k.trunkTop())))
                    throw std::logic_error("DFS: a back-step failed");
                run.knowledge().treeBackstep();
            } else {
                run.exhausted(run.current());  // the root: the trunk is down to it
                break;
            }
        }
    } catch (const SearchInterrupted&) {
        run.interrupted();
    }
    return run.finish();
}

SearchResult runSearch(Algorithm algorithm, const Graph& graph, Sensor& sensor, Problem problem,
                       const SearchOptions& options) {
    switch (algorithm) {
        case Algorithm::Osp:
            return runOsp(graph, sensor, std::move(problem), options);
        case Algorithm::Pdfs:
            return runPdfs(graph, sensor, std::move(problem), options);
        case Algorithm::PdfsForget:
            return pdfs(graph, sensor, std::move(problem), options, TreeAtGoal::Forget);
        case Algorithm::Dfs:
            return runDfs(graph, sensor, std::move(problem), options);
        case Algorithm::DStarLite:
            return runDStarLite(graph, sensor, std::move(problem), options);
    }
    throw std::invalid_argument("runSearch: unknown algorithm");
}

const char* toString(Algorithm algorithm) {
    switch (algorithm) {
        case Algorithm::Osp:
            return "osp";
        case Algorithm::Pdfs:
            return "pdfs";
        case Algorithm::PdfsForget:
            return "pdfs-forget";
        case Algorithm::Dfs:
            return "dfs";
        case Algorithm::DStarLite:
            return "dstar-lite";
    }
    return "?";
}

}  // namespace sensorplan
