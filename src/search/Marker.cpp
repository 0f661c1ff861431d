#include "sensorplan/search/Marker.h"

#include <deque>
#include <stdexcept>

#include "sensorplan/search/detail/FocusedMarker.h"
#include "sensorplan/search/detail/IncrementalMarker.h"

namespace sensorplan {
namespace {

/// One breadth-first sweep from the active goals (the marking algorithms of ch. 5.4 / 5.5).
/// Calls @p onMark(v, mark) for every vertex marked, in BFS order.
template <class OnMark, class Poll>
void sweep(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy, VertexMap<Mark>& marks,
           std::vector<VertexId>& buffer, OnMark onMark, Poll poll) {
    auto markable = [&](VertexId v) { return policy == MarkPolicy::AllVertices || !knowledge.inTree(v); };
    std::vector<VertexId> frontier, next;
    for (VertexId g : goals.activeGoals()) {
        if (!markable(g) || marks.get(g) != kUnmarked) continue;
        marks.set(g, 0);
        onMark(g, 0);
        frontier.push_back(g);
    }
    for (Mark d = 1; !frontier.empty(); ++d) {
        next.clear();
        for (VertexId v : frontier) {
            poll();
            knowledge.liveNeighbors(v, buffer);
            for (VertexId w : buffer) {
                if (marks.get(w) != kUnmarked || !markable(w)) continue;
                marks.set(w, d);
                onMark(w, d);
                next.push_back(w);
            }
        }
        frontier.swap(next);
    }
}

}  // namespace

ScratchMarker::ScratchMarker(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy)
    : Marker(knowledge, goals, policy), marks_map_(knowledge.graph().idBound(), kUnmarked) {}

void ScratchMarker::recompute() {
    for (VertexId v : touched_) marks_map_.set(v, kUnmarked);
    touched_.clear();
    sweep(
        knowledge_, goals_, policy_, marks_map_, buffer_,
        [&](VertexId v, Mark) {
            touched_.push_back(v);
            ++marks_;
        },
        [this] { poll(); });
    dirty_ = false;
}

Mark ScratchMarker::mark(VertexId v) {
    if (dirty_) recompute();
    return marks_map_.get(v);
}

std::optional<MarkedNeighbor> ScratchMarker::lowestNeighbor(VertexId v) {
    if (dirty_) recompute();
    return lowestMarked(v, marks_map_, buffer_);
}

VertexMap<Mark> referenceMarks(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy) {
    VertexMap<Mark> marks(knowledge.graph().idBound(), kUnmarked);
    std::vector<VertexId> buffer;
    sweep(
        knowledge, goals, policy, marks, buffer, [](VertexId, Mark) {}, [] {});
    return marks;
}

std::unique_ptr<Marker> makeMarker(MarkingKind kind, const Knowledge& knowledge, const GoalSet& goals,
                                   MarkPolicy policy) {
    if (kind == MarkingKind::Scratch) return std::make_unique<ScratchMarker>(knowledge, goals, policy);
    if (kind == MarkingKind::Focused) return std::make_unique<FocusedMarker>(knowledge, goals, policy);
    return std::make_unique<IncrementalMarker>(knowledge, goals, policy);
}

}  // namespace sensorplan
