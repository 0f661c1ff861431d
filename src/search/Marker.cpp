#include "sensorplan/search/Marker.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <stdexcept>

#include "sensorplan/search/detail/AdaptiveMarker.h"
#include "sensorplan/search/detail/FocusedMarker.h"
#include "sensorplan/search/detail/IncrementalMarker.h"

namespace sensorplan {
namespace {

/// One breadth-first sweep from the active goals (the marking algorithms of ch. 5.4 / 5.5).
/// Calls @p onMark(v, mark) for every vertex marked, in BFS order. @p buffers are scratch space
/// kept by the caller, so a sweep allocates nothing once they have grown.
template <class OnMark, class Poll>
void sweep(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy, VertexMap<Mark>& marks,
           SweepBuffers& buffers, OnMark onMark, Poll poll) {
    auto markable = [&](VertexId v) { return policy == MarkPolicy::AllVertices || !knowledge.inTree(v); };
    std::vector<VertexId>& frontier = buffers.frontier;
    std::vector<VertexId>& next = buffers.next;
    std::vector<VertexId>& nbrs = buffers.neighbors;
    frontier.clear();
    goals.forEachActiveGoal([&](VertexId g) {
        if (!markable(g) || marks.get(g) != kUnmarked) return;
        marks.set(g, 0);
        onMark(g, 0);
        frontier.push_back(g);
    });
    for (Mark d = 1; !frontier.empty(); ++d) {
        next.clear();
        for (VertexId v : frontier) {
            poll();
            knowledge.forEachLiveInNeighbor(v, nbrs, [&](VertexId w) {  // w -> v not closed
                if (marks.get(w) != kUnmarked || !markable(w)) return;
                marks.set(w, d);
                onMark(w, d);
                next.push_back(w);
            });
        }
        frontier.swap(next);
    }
}

}  // namespace

ScratchMarker::ScratchMarker(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy,
                             bool remarkOnEveryChange)
    : Marker(knowledge, goals, policy),
      remarkOnEveryChange_(remarkOnEveryChange),
      marks_map_(knowledge.graph(), kUnmarked) {}

void ScratchMarker::recompute() {
    // The marks of the last sweep are undone one by one, or, once they were many (a sweep over
    // most of a dense map), by clearing the whole map: a memset, or fresh zero pages when large,
    // no slower than the sweep that made them, and no list of them to keep.
    if (clearAll_ || !marks_map_.dense()) {  // a hashed map gives its table back and lists nothing
        marks_map_.clear();
        clearAll_ = false;
    } else {
        for (VertexId v : touched_) marks_map_.set(v, kUnmarked);
    }
    touched_.clear();
    const bool dense = marks_map_.dense();
    const std::size_t listLimit = marks_map_.dense() ? std::max<std::size_t>(64, marks_map_.bytes() / 64) : SIZE_MAX;
    sweep(
        knowledge_, goals_, policy_, marks_map_, buffers_,
        [&](VertexId v, Mark) {
            ++marks_;
            if (clearAll_ || !dense) return;
            if (touched_.size() < listLimit) {
                touched_.push_back(v);
            } else {
                clearAll_ = true;
                touched_.clear();
            }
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
    return lowestMarked(v, marks_map_, buffers_.neighbors);
}

VertexMap<Mark> referenceMarks(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy) {
    VertexMap<Mark> marks(knowledge.graph(), kUnmarked);
    SweepBuffers buffers;
    sweep(
        knowledge, goals, policy, marks, buffers, [](VertexId, Mark) {}, [] {});
    return marks;
}

void referenceMarks(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy, VertexMap<Mark>& marks,
                    SweepBuffers& buffers, std::vector<VertexId>& marked) {
    sweep(
        knowledge, goals, policy, marks, buffers, [&marked](VertexId v, Mark) { marked.push_back(v); }, [] {});
}

std::unique_ptr<Marker> makeMarker(MarkingKind kind, const Knowledge& knowledge, const GoalSet& goals,
                                   MarkPolicy policy, const MarkerTuning& tuning) {
    // Only the wavefront's sweep follows directed knowledge (in-neighbours); the others assume an
    // edge closed both ways.
    if (knowledge.directed())
        return std::make_unique<ScratchMarker>(knowledge, goals, policy, tuning.scratchRemarkOnEveryChange);
    switch (kind) {
        case MarkingKind::Scratch:
            return std::make_unique<ScratchMarker>(knowledge, goals, policy, tuning.scratchRemarkOnEveryChange);
        case MarkingKind::Focused: {
            auto focused = std::make_unique<FocusedMarker>(knowledge, goals, policy);
            if (tuning.focusedStallExpansions > 0) focused->setStallExpansions(tuning.focusedStallExpansions);
            return focused;
        }
        case MarkingKind::Adaptive: {
            const bool ruleSet = tuning.adaptiveFallbackFloor > 0 || tuning.adaptiveFallbackPerVertex > 0;
            if (!ruleSet && AdaptiveMarker::wavefrontFromTheStart(knowledge.graph(), goals, policy))
                break;  // incremental
            if (!ruleSet && AdaptiveMarker::focusedOnly(knowledge.graph()))
                return makeMarker(MarkingKind::Focused, knowledge, goals, policy, tuning);
            auto adaptive = std::make_unique<AdaptiveMarker>(knowledge, goals, policy, tuning.focusedStallExpansions);
            adaptive->setFallback(tuning.adaptiveFallbackFloor, tuning.adaptiveFallbackPerVertex);
            return adaptive;
        }
        case MarkingKind::Incremental:
            break;
    }
    return std::make_unique<IncrementalMarker>(knowledge, goals, policy);
}

}  // namespace sensorplan
