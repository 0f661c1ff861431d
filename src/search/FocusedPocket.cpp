// The pocket heuristic of FocusedMarker (grids), and the record of a lattice target's move that
// re-keys stacked items: split from FocusedMarker.cpp, whose header (detail/FocusedMarker.h)
// states the invariants they keep.
#include <algorithm>
#include <cstdlib>
#include <limits>

#include "sensorplan/search/detail/FocusedMarker.h"

namespace sensorplan {

// ---------------------------------------------------------------------------------------------
// The pocket heuristic (grids)
//
//
// A query stalls when the target sits in a pocket of known closed edges: the candidates' marks
// then exceed every Manhattan key around them, and the plain heuristic leaves a plateau of up to
// the whole grid below their keys (a million expansions on 1024^2 random grids, where every other
// query of the run took a few thousand; D* Lite sweeps the same plateau in its first search).
// The pocket heuristic sees the pocket: with D the breadth-first distance from the candidates
// over live edges and L the layer D = r,
//     h(x) = D(x)                  when D(x) <= r,
//     h(x) = r + |x - L|_1         otherwise.
// Admissible (a path from x to a candidate crosses L: >= |x - b|_1 + r for some b in L) and
// consistent on live edges (D changes by at most 1 along an edge, an edge leaving the ball leaves
// from L, and the Manhattan part is 1-Lipschitz). Switching keeps stored keys lower bounds:
// plain (towards t) to pocket, km + 1 (|x - t|_1 <= |x - C|_1 + 1 <= h(x) + 1); a pocket to a
// larger one in the same query (same graph, same candidates), km + 0 (for b' in L', r' = D(b')
// >= r + |b' - L|_1, so r' + |x - b'|_1 >= r + |x - L|_1); a pocket back to plain towards t,
// km + the largest h(x) - |x - t|_1, which the window bounds (leavePocket()).

std::int64_t FocusedMarker::pocketValue(const Pocket& p, VertexId v) const {
    // Inside the window its table; outside, radius + the Manhattan distance to the window's
    // nearest cell c + c's distance to the layer (every layer cell is in the window, so the
    // distance to the layer splits at c).
    const auto [col, row] = gridCell(v);
    const std::int64_t cx = std::clamp(col, p.x0, p.x0 + p.width - 1);
    const std::int64_t cy = std::clamp(row, p.y0, p.y0 + p.height - 1);
    const auto i = static_cast<std::size_t>((cy - p.y0) * p.width + (cx - p.x0));
    if (cx == col && cy == row) return p.table[i];
    return p.radius + (col > cx ? col - cx : cx - col) + (row > cy ? row - cy : cy - row) + p.edge[i];
}

bool FocusedMarker::buildPocket(Pocket& p, std::int64_t radius) {
    const auto width = static_cast<std::int64_t>(grid_->width());
    const auto height = static_cast<std::int64_t>(grid_->height());
    const auto [tcol, trow] = gridCell(target_);
    p.radius = radius;
    // Every vertex within radius of a candidate is within radius + 1 of the target.
    p.x0 = std::max<std::int64_t>(0, tcol - radius - 1);
    p.y0 = std::max<std::int64_t>(0, trow - radius - 1);
    p.width = std::min<std::int64_t>(width - 1, tcol + radius + 1) - p.x0 + 1;
    p.height = std::min<std::int64_t>(height - 1, trow + radius + 1) - p.y0 + 1;
    const auto cells = static_cast<std::size_t>(p.width * p.height);
    auto index = [&](VertexId u) {
        const auto [col, row] = gridCell(u);
        return static_cast<std::size_t>((row - p.y0) * p.width + (col - p.x0));
    };
    pocketDist_.assign(cells, -1);
    pocketFrontier_.clear();
    for (const Candidate& c : candidates_) {
        pocketDist_[index(c.vertex)] = 0;
        pocketFrontier_.push_back(c.vertex);
    }
    for (std::int64_t r = 1; r <= radius; ++r) {
        pocketNext2_.clear();
        for (VertexId x : pocketFrontier_)
            knowledge_.forEachLiveNeighbor(x, pocketNbrs_, [&](VertexId u) {
                std::int32_t& d = pocketDist_[index(u)];
                if (d >= 0 || !markable(u)) return;  // (marks pass markable vertices only)
                d = static_cast<std::int32_t>(r);
                pocketNext2_.push_back(u);
            });
        if (pocketNext2_.empty()) return false;  // the component ends inside: localBound()'s case
        pocketFrontier_.swap(pocketNext2_);
    }
    // Manhattan distance to the layer at `radius`, by the two raster passes of an L1 distance
    // transform (exact for L1 on a box, which contains the shortest L1 paths between its cells).
    constexpr std::int32_t kFar = std::numeric_limits<std::int32_t>::max() / 4;
    p.edge.assign(cells, kFar);
    for (VertexId b : pocketFrontier_) p.edge[index(b)] = 0;
    const auto w = static_cast<std::size_t>(p.width);
    for (std::size_t i = 0; i < cells; ++i) {
        if (i % w != 0) p.edge[i] = std::min(p.edge[i], p.edge[i - 1] + 1);
        if (i >= w) p.edge[i] = std::min(p.edge[i], p.edge[i - w] + 1);
    }
    for (std::size_t i = cells; i-- > 0;) {
        if (i % w != w - 1) p.edge[i] = std::min(p.edge[i], p.edge[i + 1] + 1);
        if (i + w < cells) p.edge[i] = std::min(p.edge[i], p.edge[i + w] + 1);
    }
    p.table.resize(cells);
    for (std::size_t i = 0; i < cells; ++i)
        p.table[i] = pocketDist_[i] >= 0 ? pocketDist_[i] : static_cast<std::int32_t>(radius) + p.edge[i];
    return true;
}

void FocusedMarker::growPocket() {
    const std::int64_t radius = pocketOn_ ? 2 * pocket_.radius : kPocketMinRadius;
    if (radius > kPocketMaxRadius) return;
    if (!buildPocket(pocketNext_, radius)) return;
    if (!pocketOn_) km_ += 1;
    std::swap(pocket_, pocketNext_);
    pocketOn_ = true;
    keysChanged();
    // (heuristic() with the pocket on, which is defined inline in FocusedMarker.cpp)
    for (Candidate& c : candidates_) c.h = (target_ == kNoVertex ? 0 : pocketValue(pocket_, c.vertex)) + km_;
    dirty_ = true;
}

void FocusedMarker::leavePocket(VertexId t) {
    // h_pocket(x) - |x - t|_1 over all x: inside the window cell by cell; outside, x's nearest
    // window cell c is on the window's border and h_pocket(x) = r + |x - c|_1 + edge(c), while
    // |x - t|_1 = |x - c|_1 + |c - t|_1 when t is in the window (c lies between them in each
    // coordinate) and >= |x - c|_1 - |c - t|_1 otherwise.
    const Pocket& p = pocket_;
    const auto [tcol, trow] = gridCell(t);
    const bool inside = tcol >= p.x0 && tcol < p.x0 + p.width && trow >= p.y0 && trow < p.y0 + p.height;
    std::int64_t delta = 0;
    for (std::int64_t y = 0; y < p.height; ++y)
        for (std::int64_t x = 0; x < p.width; ++x) {
            const auto i = static_cast<std::size_t>(y * p.width + x);
            const std::int64_t d = std::abs(p.x0 + x - tcol) + std::abs(p.y0 + y - trow);
            delta = std::max<std::int64_t>(delta, p.table[i] - d);
            if (x == 0 || y == 0 || x == p.width - 1 || y == p.height - 1)
                delta = std::max<std::int64_t>(delta, p.radius + p.edge[i] + (inside ? -d : d));
        }
    pocketOn_ = false;
    km_ += delta;
    target_ = t;
    keysChanged();
}

void FocusedMarker::onStall() {
    stallAt_ *= 2;
    growPocket();
}

// ---------------------------------------------------------------------------------------------
// Key epochs (stacks_)

void FocusedMarker::keysChanged(bool plainMove) {
    ++epoch_;
    if (!plainMove)
        for (KeyEpoch& e : epochs_) e.epoch = kNoEpoch;
    if (stacked_ && radix_ != nullptr && !packed_ && target_ != kNoVertex && !pocketOn_) recordEpoch();
    if (plainMove) {
        openGeneration();
    } else {
        forgetGenerations();
    }
}

void FocusedMarker::recordEpoch() {
    // (targetDigits_ are target_'s: retarget() decodes them before, and the other callers keep it)
    KeyEpoch& now = epochs_[epoch_ % kEpochsKept];
    now.epoch = epoch_;
    now.km = km_;
    now.digits = targetDigits_;
    for (KeyEpoch& e : epochs_) {
        e.changed.clear();
        if (e.epoch == kNoEpoch) continue;
        for (std::size_t j = 0; j < targetDigits_.size(); ++j)
            if (e.digits[j] != targetDigits_[j]) e.changed.push_back(j);
    }
}

}  // namespace sensorplan
