#include "sensorplan/search/detail/IncrementalMarker.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace sensorplan {

// ---------------------------------------------------------------------------------------------
// MarkStack

Mark MarkStack::popLowest(IdVector& out) {
    const Mark m = lowest_;
    out = std::move(buckets_[static_cast<std::size_t>(m)].ids);
    buckets_[static_cast<std::size_t>(m)] = Bucket();
    size_ -= out.size();
    if (size_ > 0)
        while (buckets_[static_cast<std::size_t>(lowest_)].ids.empty()) ++lowest_;
    return m;
}

void MarkStack::popTop() {
    buckets_[static_cast<std::size_t>(lowest_)].ids.pop_back();
    --size_;
    if (size_ > 0)
        while (buckets_[static_cast<std::size_t>(lowest_)].ids.empty()) ++lowest_;
}

void MarkStack::clear() {
    for (auto& b : buckets_) b = Bucket();
    size_ = 0;
    lowest_ = 0;
}

// ---------------------------------------------------------------------------------------------
// IncrementalMarker

IncrementalMarker::IncrementalMarker(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy)
    : Marker(knowledge, goals, policy), marks_map_(knowledge.graph(), kUnmarked) {
    reset();
}

void IncrementalMarker::setMark(VertexId v, Mark m) {
    if (marks_map_.dense() && !touchedAll_ && m != kUnmarked && marks_map_.get(v) == kUnmarked) {
        if (touched_.size() >= 4096 && touched_.size() > marks_map_.bytes() / sizeof(Mark) / 16) {
            touchedAll_ = true;
            touched_.clear();
        } else {
            touched_.push_back(v);
        }
    }
    marks_map_.set(v, m);
}

void IncrementalMarker::reset() {
    // "mark all goals with zero; mark_stack = goals; clear_stack = ()"
    // A dense map is reset vertex by vertex (clearing it whole costs its size); a hashed one gives
    // its table back, so marks cost no list of marked vertices on a huge lattice.
    if (marks_map_.dense() && !touchedAll_) {
        for (VertexId v : touched_) marks_map_.set(v, kUnmarked);
        touched_.clear();
    } else {
        touchedAll_ = false;
        marks_map_.clear();
    }
    clear_stack_.clear();
    mark_stack_.clear();
    goals_.forEachActiveGoal([&](VertexId g) {
        if (!markable(g) || marks_map_.get(g) != kUnmarked) return;
        setMark(g, 0);
        ++marks_;
        mark_stack_.push(g, 0);
    });
}

bool IncrementalMarker::hasLowNeighbor(VertexId v, Mark m) {
    knowledge_.liveNeighbors(v, nbrs2_);
    for (VertexId w : nbrs2_)
        if (marks_map_.get(w) == m - 1 && markable(w)) return true;
    return false;
}

void IncrementalMarker::checkSupport(VertexId v) {
    const Mark m = marks_map_.get(v);
    if (m == kUnmarked || m == 0 || !markable(v)) return;
    if (!hasLowNeighbor(v, m)) clear_stack_.push(v, m);
}

void IncrementalMarker::onEdgeClosed(VertexId u, VertexId v) {
    // OSP's trigger: the vertex that just lost the edge to its sole low neighbour is unsupported.
    // Checked on both ends, so it holds whichever end was the robot's.
    const Mark mu = marks_map_.get(u), mv = marks_map_.get(v);
    if (mu != kUnmarked && mv == mu - 1) checkSupport(u);
    if (mv != kUnmarked && mu == mv - 1) checkSupport(v);
}

void IncrementalMarker::onTreeEntered(VertexId v) {
    // P-DFS's trigger: a visited vertex may carry no mark. Clearing it (clear_next) finds the
    // vertices that depended on it: the invalid roots of ch. 6.3.
    if (policy_ != MarkPolicy::UnvisitedOnly) return;
    const Mark m = marks_map_.get(v);
    if (m != kUnmarked) clear_stack_.push(v, m);
}

void IncrementalMarker::onGoalsRetired(const std::vector<VertexId>& vertices) {
    for (VertexId v : vertices)
        if (marks_map_.get(v) == 0) clear_stack_.push(v, 0);
}

namespace {
/// Drops stale entries (vertex no longer carrying the entry's mark) from the top of a stack until
/// its lowest bucket ends in a live entry, so that lowest() is the lowest live mark. Only the top
/// is looked at: a live entry is never re-scanned (each stale one is dropped once), where a filter
/// of the whole lowest bucket at every call cost 93% of cover-osp's time on a 1024^2 open map
/// (issue 25). The stale entries it leaves inside a bucket are skipped by clear_next() and
/// mark_next(), which re-check every entry they pop, so the marks and their order are the same.
template <class MarkOf>
void settle(MarkStack& stack, MarkOf markOf) {
    while (!stack.empty() && markOf(stack.top()) != stack.lowest()) stack.popTop();
}
}  // namespace

void IncrementalMarker::clear_next() {
    // clear_frontier = pop lowest vertices from clear_stack
    const Mark m = clear_stack_.popLowest(frontier_);
    std::size_t k = 0;
    for (std::size_t i = 0; i < frontier_.size(); ++i) {
        const VertexId v = frontier_[i];
        if (marks_map_.get(v) == m) {
            marks_map_.set(v, kUnmarked);  // clear marks from clear_frontier
            frontier_.set(k++, v);
        }
    }
    frontier_.truncate(k);
    for (VertexId v : frontier_) {
        poll();
        knowledge_.liveNeighbors(v, nbrs_);
        for (VertexId w : nbrs_) {
            const Mark mw = marks_map_.get(w);
            if (mw == kUnmarked || !markable(w)) continue;
            if (mw == m + 1 && !goals_.isGoal(w) && !hasLowNeighbor(w, mw))
                clear_stack_.push(w, mw);  // more_to_clear: dependent neighbours
            else
                mark_stack_.pushPruning(w, mw, markOf());  // marked_boundary: other marked neighbours
        }
    }
}

void IncrementalMarker::mark_next() {
    // mark_frontier = pop all lowest vertices from mark_stack; remove unmarked ones
    const Mark m = mark_stack_.popLowest(frontier_);
    for (VertexId v : frontier_) {
        if (marks_map_.get(v) != m || !markable(v)) continue;
        poll();
        knowledge_.liveNeighbors(v, nbrs_);
        for (VertexId w : nbrs_) {
            if (marks_map_.get(w) != kUnmarked || !markable(w)) continue;
            setMark(w, m + 1);  // more_to_mark
            ++marks_;
            mark_stack_.pushPruning(w, m + 1, markOf());
        }
    }
}

bool IncrementalMarker::propagate_marks() {
    const auto markOf = this->markOf();
    for (;;) {
        settle(clear_stack_, markOf);
        settle(mark_stack_, markOf);
        while (mark_stack_.empty() && !clear_stack_.empty()) {
            clear_next();
            settle(clear_stack_, markOf);
            settle(mark_stack_, markOf);
        }
        if (mark_stack_.empty()) return true;  // marking complete
        while (!clear_stack_.empty() && clear_stack_.lowest() <= mark_stack_.lowest() + 2) {
            clear_next();
            settle(clear_stack_, markOf);
            settle(mark_stack_, markOf);
            if (mark_stack_.empty()) break;
        }
        if (mark_stack_.empty()) continue;  // the clearing invalidated the whole boundary: start over
        mark_next();
        return false;
    }
}

std::optional<MarkedNeighbor> IncrementalMarker::lowestNeighbor(VertexId v) {
    // The replacement of ch. 6's stopping rule ("propagate while the current vertex has no marked
    // neighbour"), which reads stale marks and livelocks OSP (the 3x2 case in the header): a
    // neighbour's mark is returned only once it is exact -- below every mark still to be cleared
    // and at most one above the re-marking frontier -- and, when it is exactly one above, only
    // once no unmarked neighbour before it in graph order can still tie with it.
    const auto markOf = this->markOf();
    // A vertex not yet (re)marked gets at least lowest(mark_stack) + 1: when the lowest neighbour
    // carries exactly that, an unmarked neighbour may still get the same mark, and the first in
    // graph order wins the tie (lowestMarked(), the from-scratch BFS's answer). Seen when goals
    // are retired away from the vertex asked about (tests/search/retired_group_marks_test.cpp):
    // its neighbourhood was cleared and the frontier re-marking it has not passed yet. nbrs_ holds
    // v's live neighbours in graph order (lowestMarked() filled it).
    auto noTieBefore = [this](const MarkedNeighbor& best) {
        for (VertexId w : nbrs_) {
            if (w == best.vertex) return true;
            if (marks_map_.get(w) == kUnmarked && markable(w)) return false;
        }
        return true;
    };
    for (;;) {
        settle(clear_stack_, markOf);
        settle(mark_stack_, markOf);
        const std::optional<MarkedNeighbor> best = lowestMarked(v, marks_map_, nbrs_);
        if (clear_stack_.empty() && mark_stack_.empty()) return best;
        if (best && (clear_stack_.empty() || best->mark < clear_stack_.lowest()) &&
            (mark_stack_.empty() || best->mark <= mark_stack_.lowest() ||
             (best->mark == mark_stack_.lowest() + 1 && noTieBefore(*best))))
            return best;
        propagate_marks();
    }
}

// ---------------------------------------------------------------------------------------------
// CheckedMarker

CheckedMarker::CheckedMarker(std::unique_ptr<Marker> inner, std::uint64_t checkOneIn)
    : Marker(inner->knowledge(), inner->goals(), inner->policy()),
      inner_(std::move(inner)),
      checkOneIn_(checkOneIn == 0 ? 1 : checkOneIn),
      ref_(knowledge_.graph(), kUnmarked) {}

std::optional<MarkedNeighbor> CheckedMarker::lowestNeighbor(VertexId v) {
    const auto got = inner_->lowestNeighbor(v);
    if (checkOneIn_ > 1) {
        // splitmix64 of the read's number: a fixed subset of about one read in checkOneIn_,
        // spread without a stride a periodic error could slip between.
        std::uint64_t z = reads_++ + 0x9E3779B97F4A7C15ull;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        if ((z ^ (z >> 31)) % checkOneIn_ != 0) return got;
    } else {
        ++reads_;
    }
    ++checks_;
    referenceMarks(knowledge_, goals_, policy_, ref_, refBuffers_, refMarked_);
    const std::optional<MarkedNeighbor> want = lowestMarked(v, ref_, nbrs_);
    // Back to no marks for the next check: vertex by vertex (a hashed map gives its table back).
    if (ref_.dense())
        for (VertexId w : refMarked_) ref_.set(w, kUnmarked);
    else
        ref_.clear();
    refMarked_.clear();
    const auto show = [](const std::optional<MarkedNeighbor>& n) {
        return n ? "vertex " + std::to_string(n->vertex) + " mark " + std::to_string(n->mark) : std::string("none");
    };
    if (got.has_value() != want.has_value() || (got && (got->vertex != want->vertex || got->mark != want->mark)))
        throw std::logic_error("CheckedMarker: lowest neighbour of vertex " + std::to_string(v) + ": marker says " +
                               show(got) + ", from-scratch BFS says " + show(want));
    return got;
}

}  // namespace sensorplan
