#include "sensorplan/search/detail/AdaptiveMarker.h"

namespace sensorplan {
namespace {
/// Thrown out of the focused marker's poll (through its interrupt callback) when the rule fires
/// in the middle of a query; the marker is dropped, so the state it leaves does not matter.
struct FallBackNow {};
}  // namespace

AdaptiveMarker::AdaptiveMarker(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy,
                               std::uint64_t focusedStallExpansions)
    : Marker(knowledge, goals, policy),
      focused_(std::make_unique<FocusedMarker>(knowledge, goals, policy)),
      floor_(isCoverage(knowledge.graph(), goals) ? kCoverFallbackFloor : kFallbackFloor) {
    if (focusedStallExpansions > 0) focused_->setStallExpansions(focusedStallExpansions);
    installPoll();
}

void AdaptiveMarker::installPoll() {
    // The focused marker polls once every 1024 steps of a query: the rule is tested there too, so
    // that one query that never ends (a heuristic that stops pruning at the first) is cut short.
    focused_->setInterrupt([this] {
        if (interrupt_ && interrupt_()) return true;
        if (pastRule()) throw FallBackNow{};
        return false;
    });
}

bool AdaptiveMarker::pastRule() const {
    const std::uint64_t work = focused_->pops() + focused_->localVisits();
    return work >= floor_ && work / perVertex_ > focused_->touchedSinceReset();
}

void AdaptiveMarker::setFallback(std::uint64_t floor, std::uint64_t perVertex) {
    if (floor > 0) floor_ = floor;
    if (perVertex > 0) perVertex_ = perVertex;
}

void AdaptiveMarker::reset() {
    active().reset();
}
void AdaptiveMarker::onEdgeClosed(VertexId u, VertexId v) {
    active().onEdgeClosed(u, v);
}
void AdaptiveMarker::onTreeEntered(VertexId v) {
    active().onTreeEntered(v);
}
void AdaptiveMarker::onGoalsRetired(const std::vector<VertexId>& vertices) {
    active().onGoalsRetired(vertices);
}

std::uint64_t AdaptiveMarker::marksMade() const {
    return focusedMarks_ + (incremental_ ? incremental_->marksMade() : focused_->marksMade());
}

void AdaptiveMarker::setInterrupt(std::function<bool()> interrupt) {
    interrupt_ = std::move(interrupt);
    if (incremental_) incremental_->setInterrupt(interrupt_);  // (the focused marker's poll reads interrupt_)
}

std::optional<MarkedNeighbor> AdaptiveMarker::lowestNeighbor(VertexId v) {
    if (!incremental_) {
        try {
            const std::optional<MarkedNeighbor> out = focused_->lowestNeighbor(v);
            // The answer is exact either way; the switch only decides who answers the next query.
            if (pastRule()) fallBack();
            return out;
        } catch (const FallBackNow&) {
            fallBack();  // and the wavefront answers this query
        }
    }
    return incremental_->lowestNeighbor(v);
}

void AdaptiveMarker::fallBack() {
    focusedMarks_ = focused_->marksMade();
    focused_.reset();  // its states and queue go now: the wavefront keeps its own
    // A fresh marker: its reset() marks the active goals with zero (counted as marks, as any
    // marker counts them) and its first query marks as far as the agent needs.
    incremental_ = std::make_unique<IncrementalMarker>(knowledge_, goals_, policy_);
    if (interrupt_) incremental_->setInterrupt(interrupt_);
}

}  // namespace sensorplan
