#include "sensorplan/search/DStarLite.h"

#include <functional>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/VertexMap.h"
#include "sensorplan/search/detail/AgentRun.h"

namespace sensorplan {
namespace {

/// Path cost in edges; kInf for no (known) path.
using Cost = std::uint32_t;
constexpr Cost kInf = std::numeric_limits<Cost>::max();

Cost plusOne(Cost c) {
    return c == kInf ? kInf : c + 1;
}

/// [k1; k2] of the paper, compared lexicographically.
struct Key {
    std::uint64_t k1 = 0;
    std::uint64_t k2 = 0;
    bool operator<(const Key& o) const { return k1 < o.k1 || (k1 == o.k1 && k2 < o.k2); }
};
constexpr Key kInfKey{std::numeric_limits<std::uint64_t>::max(), std::numeric_limits<std::uint64_t>::max()};

/// The priority queue U: a binary min-heap of vertices by key that knows where each vertex sits,
/// so Update and Remove of any vertex are O(log n).
class KeyedHeap {
  public:
    explicit KeyedHeap(const Graph& graph) : position_(graph, 0u) {}

    bool contains(VertexId v) const { return position_.get(v) != 0; }
    Key topKey() const { return heap_.empty() ? kInfKey : heap_.front().key; }
    VertexId top() const { return heap_.front().vertex; }

    void insert(VertexId v, Key key) {
        if (heap_.size() >= std::numeric_limits<std::uint32_t>::max() - 1)
            throw std::length_error("D* Lite: the priority queue outgrew 2^32 entries");
        heap_.push_back({key, v});
        siftUp(heap_.size() - 1);
    }

    /// @pre contains(v)
    void update(VertexId v, Key key) {
        const std::size_t i = position_.get(v) - 1;
        const Key old = heap_[i].key;
        heap_[i].key = key;
        if (key < old)
            siftUp(i);
        else
            siftDown(i);
    }

    /// @pre contains(v)
    void remove(VertexId v) {
        const std::size_t i = position_.get(v) - 1;
        position_.set(v, 0);
        const Entry last = heap_.back();
        heap_.pop_back();
        if (i == heap_.size()) return;
        const Key old = heap_[i].key;
        place(i, last);
        if (last.key < old)
            siftUp(i);
        else
            siftDown(i);
    }

  private:
    struct Entry {
        Key key;
        VertexId vertex;
    };

    void place(std::size_t i, const Entry& e) {
        heap_[i] = e;
        position_.set(e.vertex, static_cast<std::uint32_t>(i + 1));
    }

    void siftUp(std::size_t i) {
        const Entry e = heap_[i];
        while (i > 0) {
            const std::size_t parent = (i - 1) / 2;
            if (!(e.key < heap_[parent].key)) break;
            place(i, heap_[parent]);
            i = parent;
        }
        place(i, e);
    }

    void siftDown(std::size_t i) {
        const Entry e = heap_[i];
        const std::size_t n = heap_.size();
        for (;;) {
            std::size_t child = 2 * i + 1;
            if (child >= n) break;
            if (child + 1 < n && heap_[child + 1].key < heap_[child].key) ++child;
            if (!(heap_[child].key < e.key)) break;
            place(i, heap_[child]);
            i = child;
        }
        place(i, e);
    }

    std::vector<Entry> heap_;
    VertexMap<std::uint32_t> position_;  // 1 + index in heap_, 0 = not queued
};

/// g and rhs of one vertex.
struct Values {
    Cost g = kInf;
    Cost rhs = kInf;
};

/// The search of Fig. 4 of the paper, backwards from the goals: s_goal is the set of active goals
/// (rhs = 0), s_start the agent. A vertex is a goal exactly when its rhs is 0 (every other rhs is
/// 1 + some g, at least 1), which is the paper's test "s != s_goal" without a goal-set look-up.
/// Pred(s) = Succ(s) = the live neighbours of s (edges not known closed, cost 1); closed edges
/// cost infinity and are skipped, which changes no value the paper's loops would compute.
class DStarLiteSearch {
  public:
    DStarLiteSearch(const Knowledge& knowledge, const GoalSet& goals, VertexId start, std::function<bool()> interrupt)
        : knowledge_(knowledge),
          graph_(knowledge.graph()),
          values_(graph_, Values{}),
          queue_(graph_),
          start_(start),
          last_(start),
          interrupt_(std::move(interrupt)) {
        // Initialize(): km = 0, rhs(goal) = 0 for every active goal, U = the goals.
        for (VertexId v : goals.activeGoals()) {
            values_.set(v, Values{kInf, 0});
            ++marks_;
            queue_.insert(v, Key{h(v), 0});
        }
    }

    const std::uint64_t& marks() const { return marks_; }
    std::uint64_t expansions() const { return expansions_; }

    /// The agent moved (no edge cost changed).
    void moveTo(VertexId v) { start_ = v; }

    /// The move from the agent's vertex @p u to @p v failed: c(u, v) = c(v, u) = infinity (the
    /// knowledge already says so).
    void edgeClosed(VertexId u, VertexId v) {
        beforeChange();
        for (const auto& [a, b] : {std::pair{u, v}, std::pair{v, u}}) {
            Values x = values_.get(a);
            if (x.rhs != 0 && x.rhs == plusOne(values_.get(b).g)) {
                setRhs(a, x, bestSuccessor(a));
                updateVertex(a, x);
            }
        }
    }

    /// These vertices stopped being goals: their rhs is no longer 0 but the best over their successors.
    void goalsRetired(const std::vector<VertexId>& vertices) {
        beforeChange();
        for (VertexId v : vertices) {
            Values x = values_.get(v);
            setRhs(v, x, bestSuccessor(v));
            updateVertex(v, x);
        }
    }

    /// ComputeShortestPath() of Fig. 4, polling the interrupt every 1024 iterations.
    void computeShortestPath() {
        std::uint32_t polls = 0;
        for (;;) {
            if (interrupt_ && (++polls & 1023u) == 0 && interrupt_()) throw SearchInterrupted();
            const Values s = values_.get(start_);
            if (!(queue_.topKey() < key(start_, s) || s.rhs > s.g)) break;
            const VertexId u = queue_.top();
            const Key kOld = queue_.topKey();
            Values x = values_.get(u);
            const Key kNew = key(u, x);
            if (kOld < kNew) {
                queue_.update(u, kNew);
                continue;
            }
            ++expansions_;
            knowledge_.liveNeighbors(u, around_);
            if (x.g > x.rhs) {  // overconsistent: g becomes rhs, the predecessors may improve
                x.g = x.rhs;
                values_.set(u, x);
                ++marks_;
                queue_.remove(u);
                const Cost via = plusOne(x.g);
                for (VertexId p : around_) {
                    Values y = values_.get(p);
                    if (y.rhs != 0 && via < y.rhs) {
                        setRhs(p, y, via);
                        updateVertex(p, y);
                    }
                }
            } else {  // underconsistent: g becomes infinity, predecessors that used it look again
                const Cost viaOld = plusOne(x.g);
                x.g = kInf;
                values_.set(u, x);
                ++marks_;
                updateVertex(u, x);
                for (VertexId p : around_) {
                    Values y = values_.get(p);
                    if (y.rhs != 0 && y.rhs == viaOld) {
                        setRhs(p, y, bestSuccessor(p));
                        updateVertex(p, y);
                    }
                }
            }
        }
    }

    /// The live neighbour s' of the agent with the least 1 + g(s'), the first in graph order on
    /// ties; kNoVertex when rhs(agent) is infinite (no path to an active goal is known possible).
    VertexId nextMove() {
        if (values_.get(start_).rhs == kInf) return kNoVertex;
        knowledge_.liveNeighbors(start_, around_);
        VertexId best = kNoVertex;
        Cost bestCost = kInf;
        for (VertexId w : around_) {
            const Cost c = plusOne(values_.get(w).g);
            if (c < bestCost) {
                best = w;
                bestCost = c;
            }
        }
        if (best == kNoVertex)
            throw std::logic_error("D* Lite: finite rhs at the agent but no neighbour with finite g");
        return best;
    }

  private:
    std::uint64_t h(VertexId s) const { return graph_.distanceLowerBound(s, start_); }

    /// CalculateKey(s).
    Key key(VertexId s, const Values& x) const {
        const Cost m = std::min(x.g, x.rhs);
        if (m == kInf) return kInfKey;
        return Key{m + h(s) + km_, m};
    }

    /// Before the first change after the agent moved: km += h(s_last, s_start), s_last = s_start.
    void beforeChange() {
        km_ += graph_.distanceLowerBound(last_, start_);
        last_ = start_;
    }

    /// min over the live neighbours s' of s of 1 + g(s').
    Cost bestSuccessor(VertexId s) {
        knowledge_.liveNeighbors(s, successors_);
        Cost best = kInf;
        for (VertexId w : successors_) best = std::min(best, plusOne(values_.get(w).g));
        return best;
    }

    void setRhs(VertexId s, Values& x, Cost rhs) {
        if (x.rhs == rhs) return;
        x.rhs = rhs;
        values_.set(s, x);
        ++marks_;
    }

    /// UpdateVertex(u) of Fig. 4, given u's current values.
    void updateVertex(VertexId u, const Values& x) {
        const bool queued = queue_.contains(u);
        if (x.g != x.rhs) {
            if (queued)
                queue_.update(u, key(u, x));
            else
                queue_.insert(u, key(u, x));
        } else if (queued) {
            queue_.remove(u);
        }
    }

    const Knowledge& knowledge_;
    const Graph& graph_;
    VertexMap<Values> values_;
    KeyedHeap queue_;
    VertexId start_;
    VertexId last_;
    std::uint64_t km_ = 0;
    std::function<bool()> interrupt_;
    std::uint64_t marks_ = 0;
    std::uint64_t expansions_ = 0;
    std::vector<VertexId> around_;      // neighbours of the vertex being expanded
    std::vector<VertexId> successors_;  // neighbours of a predecessor whose rhs is recomputed
};

}  // namespace

SearchResult runDStarLite(const Graph& graph, Sensor& sensor, Problem problem, const SearchOptions& options) {
    detail::AgentRun run(graph, sensor, std::move(problem), options, std::nullopt);
    DStarLiteSearch search(run.knowledge(), run.goals(), run.current(), options.shouldStop);
    run.countMarksWith(&search.marks());
    std::vector<VertexId> retired;
    if (!run.arrived(&retired)) {
        try {
            if (!retired.empty()) search.goalsRetired(retired);  // a cover-goal start inside a goal group
            if (run.goals().anyActive()) search.computeShortestPath();
            while (!run.shouldStop()) {
                if (!run.goals().anyActive()) {  // cover-goal: every group reached
                    run.exhausted();
                    break;
                }
                const VertexId next = search.nextMove();
                if (next == kNoVertex) {
                    run.exhausted();
                    break;
                }
                if (run.tryMove(next)) {
                    search.moveTo(next);
                    retired.clear();
                    if (run.arrived(&retired)) break;
                    if (retired.empty() || !run.goals().anyActive()) continue;
                    search.goalsRetired(retired);
                } else {
                    search.edgeClosed(run.current(), next);
                }
                search.computeShortestPath();
            }
        } catch (const SearchInterrupted&) {
            run.interrupted();
        }
    }
    SearchResult result = run.finish();
    result.expansions = search.expansions();
    return result;
}

}  // namespace sensorplan
