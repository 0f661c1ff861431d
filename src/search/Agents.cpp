#include "sensorplan/search/Agents.h"

#include <chrono>
#include <memory>
#include <stdexcept>

#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/detail/IncrementalMarker.h"

namespace sensorplan {
namespace {

using Clock = std::chrono::steady_clock;

/// The state one run of an agent shares across its steps: knowledge, marker, position, result.
/// Moves along edges already known open need no sensing (the world is static); they are still
/// moves and are logged as attempts that succeeded.
class Run {
  public:
    Run(const Graph& graph, Sensor& sensor, Problem problem, const SearchOptions& options, MarkPolicy policy)
        : sensor_(sensor),
          problem_(std::move(problem)),
          options_(options),
          owned_(options.knowledge ? nullptr : std::make_unique<Knowledge>(graph)),
          knowledge_(options.knowledge ? *options.knowledge : *owned_) {
        if (!graph.isVertex(problem_.start))
            throw std::invalid_argument("search: the start " + std::to_string(problem_.start) + " is not a vertex");
        if (&knowledge_.graph() != &graph)
            throw std::invalid_argument("search: the knowledge handed over belongs to another graph");
        if (options.knowledge) knowledge_.forgetVisits();
        std::unique_ptr<Marker> m = makeMarker(options.marking, knowledge_, problem_.goals, policy);
        marker_ =
            options.checkMarks ? std::make_unique<CheckedMarker>(std::move(m), options.checkMarksOneIn) : std::move(m);
        if (options.shouldStop) marker_->setInterrupt(options.shouldStop);
        current_ = problem_.start;
        knowledge_.visit(current_);
        result_.trajectory.push_back(current_);
        started_ = Clock::now();
    }

    Knowledge& knowledge() { return knowledge_; }
    Marker& marker() { return *marker_; }
    VertexId current() const { return current_; }
    bool findGoal() const { return problem_.kind == ProblemKind::FindGoal; }
    GoalSet& goals() { return problem_.goals; }

    bool shouldStop() {
        if (options_.shouldStop && options_.shouldStop()) {
            result_.stopped = true;
            return true;
        }
        return false;
    }

    /// Tries to move to the neighbour @p to. @return true when the robot is now there.
    bool tryMove(VertexId to) {
        const VertexId from = current_;
        bool ok = true;
        if (knowledge_.edge(from, to) != EdgeStatus::Open) {
            const auto t0 = Clock::now();
            ok = sensor_.tryMove(from, to);
            sensorTime_ += Clock::now() - t0;
            knowledge_.setEdge(from, to, ok ? EdgeStatus::Open : EdgeStatus::Closed);
        }
        if (options_.logAttempts) result_.attempts.push_back({from, to, ok});
        if (ok) {
            ++result_.moves;
            current_ = to;
            knowledge_.visit(to);
            result_.trajectory.push_back(to);
        } else {
            ++result_.failedMoves;
            marker_->onEdgeClosed(from, to);
        }
        if (options_.progress) {
            options_.progress->moves = result_.moves;
            options_.progress->failedMoves = result_.failedMoves;
            options_.progress->marks = marker_->marksMade();
        }
        return ok;
    }

    /// Called after every successful move. @return true when the search is over (find-goal reached).
    bool arrived() {
        if (!problem_.goals.isGoal(current_)) return false;
        ++result_.goalsReached;
        if (findGoal()) {
            result_.reached = true;
            return true;
        }
        marker_->onGoalsRetired(problem_.goals.retire(current_));
        return false;
    }

    /// Runs the agent's loop, turning an interrupted marking into result.stopped.
    template <class Loop>
    void guard(Loop loop) {
        try {
            loop();
        } catch (const SearchInterrupted&) {
            result_.stopped = true;
        }
    }

    /// The search has run out of marked neighbours: whatever goal is left is unreachable.
    void exhausted() { result_.unreachable = problem_.goals.anyActive(); }

    SearchResult finish() {
        result_.marks = marker_->marksMade();
        result_.covered = knowledge_.visitedCount();
        const std::chrono::duration<double> total = Clock::now() - started_;
        result_.planSeconds = std::max(0.0, total.count() - sensorTime_.count());
        if (options_.progress) options_.progress->marks = result_.marks;
        return std::move(result_);
    }

  private:
    Sensor& sensor_;
    Problem problem_;
    const SearchOptions& options_;
    std::unique_ptr<Knowledge> owned_;  // when the caller hands over no knowledge
    Knowledge& knowledge_;
    std::unique_ptr<Marker> marker_;
    VertexId current_;
    SearchResult result_;
    Clock::time_point started_;
    std::chrono::duration<double> sensorTime_{0};
};

/// P-DFS's back-search (ch. 5.5): walk back along the trunk to the first visited vertex with a
/// marked neighbour. @return false when no trunk vertex has one.
bool backtrackToMarked(Run& run) {
    const auto& trunk = run.knowledge().trunk();
    std::size_t target = trunk.size();
    for (std::size_t i = trunk.size() - 1; i-- > 0;)
        if (run.marker().lowestNeighbor(trunk[i])) {
            target = i;
            break;
        }
    if (target == trunk.size()) return false;
    while (run.knowledge().trunk().size() - 1 > target) {
        const VertexId parent = run.knowledge().trunk()[run.knowledge().trunk().size() - 2];
        if (!run.tryMove(parent)) throw std::logic_error("P-DFS: a back-step along an open tree edge failed");
        run.knowledge().treeBackstep();
    }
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
    run.guard([&] {
        while (!run.shouldStop()) {
            const auto next = run.marker().lowestNeighbor(run.current());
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
            } else if (!backtrackToMarked(run)) {
                run.exhausted();
                break;
            }
        }
    });
    return run.finish();
}

}  // namespace

SearchResult runOsp(const Graph& graph, Sensor& sensor, Problem problem, const SearchOptions& options) {
    Run run(graph, sensor, std::move(problem), options, MarkPolicy::AllVertices);
    if (run.arrived()) return run.finish();
    run.guard([&] {
        while (!run.shouldStop()) {
            const auto next = run.marker().lowestNeighbor(run.current());
            if (!next) {
                run.exhausted();
                break;
            }
            if (run.tryMove(next->vertex) && run.arrived()) break;
        }
    });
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
    run.guard([&] {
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
            } else if (run.knowledge().trunk().size() > 1) {
                const auto& trunk = run.knowledge().trunk();
                if (!run.tryMove(trunk[trunk.size() - 2])) throw std::logic_error("DFS: a back-step failed");
                run.knowledge().treeBackstep();
            } else {
                run.exhausted();
                break;
            }
        }
    });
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
    }
    return "?";
}

}  // namespace sensorplan
