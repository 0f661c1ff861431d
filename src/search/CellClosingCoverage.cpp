#include "sensorplan/search/CellClosingCoverage.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <random>
#include <stdexcept>

namespace sensorplan {

namespace {

using Clock = std::chrono::steady_clock;

// Directions in clockwise order, so that right = heading + 1 and left = heading + 3. Compass names
// as in GridGraph: north is y - 1.
enum Direction : int { kNorth = 0, kEast = 1, kSouth = 2, kWest = 3 };
constexpr std::array<int, 4> kDx = {0, 1, 0, -1};
constexpr std::array<int, 4> kDy = {-1, 0, 1, 0};

constexpr std::uint8_t kUnreachable = CellClosingView::kUnreachableFlag;
constexpr std::uint8_t kClosed = CellClosingView::kClosedFlag;

/// One run of the ch. 3.3 algorithm; holds the robot's knowledge of the grid.
class CellClosingRun {
  public:
    CellClosingRun(const GridGraph& grid, Sensor& sensor, VertexId start, const CellClosingOptions& options)
        : grid_(grid),
          sensor_(sensor),
          options_(options),
          visits_(grid.idBound(), 0),
          flags_(grid.idBound(), 0),
          current_(start),
          rng_(options.seed) {}

    CellClosingResult run();

  private:
    /// The cell one step from @p v in direction @p d, or kNoVertex off the grid.
    VertexId step(VertexId v, int d) const {
        const int x = grid_.x(v) + kDx[d], y = grid_.y(v) + kDy[d];
        return grid_.inside(x, y) ? grid_.id(x, y) : kNoVertex;
    }
    bool unknown(VertexId v) const { return visits_[v] == 0 && (flags_[v] & kUnreachable) == 0; }
    /// "X" of the closing criteria: off the grid, unreachable or closed.
    bool barrier(int x, int y) const { return !grid_.inside(x, y) || flags_[grid_.id(x, y)] != 0; }
    bool closable(VertexId v) const;
    void closeAround(VertexId entered);
    void tryClose(VertexId v);
    /// Picks the next cell to try, kNoVertex when no admissible neighbour is left.
    VertexId choose(int& direction);
    bool trapped() const;
    void enter(VertexId v, int direction);
    void markUnreachable(VertexId v);
    void notify() const {
        if (options_.observer) options_.observer(CellClosingView(visits_, flags_, current_, doors_));
    }

    const GridGraph& grid_;
    Sensor& sensor_;
    const CellClosingOptions& options_;
    std::vector<std::uint32_t> visits_;
    std::vector<std::uint8_t> flags_;
    VertexId current_;
    // The initial heading of r-f-l-b: the thesis gives none (ch. 3.3.2 names the scheme only);
    // north (y - 1) is our choice, so the first tie goes east, then north, west, south.
    int heading_ = kNorth;
    std::int64_t doors_ = 0;
    std::uint64_t idleMoves_ = 0;  // successful moves since something new was learnt
    std::mt19937_64 rng_;
    CellClosingResult result_;
};

bool CellClosingRun::closable(VertexId v) const {
    if (v == current_ || visits_[v] == 0 || flags_[v] != 0) return false;
    const int x = grid_.x(v), y = grid_.y(v);
    std::array<bool, 4> blocked{};
    int count = 0;
    for (int d = 0; d < 4; ++d) {
        blocked[d] = barrier(x + kDx[d], y + kDy[d]);
        count += blocked[d] ? 1 : 0;
    }
    if (count >= 3) return true;  // criterion 1: a dead end
    for (int d = 0; d < 4; ++d) {
        const int e = (d + 1) % 4;
        if (!blocked[d] || !blocked[e]) continue;
        // Criterion 2: the two open neighbours both touch the opposite corner, which stays walkable.
        const int cx = x - kDx[d] - kDx[e], cy = y - kDy[d] - kDy[e];
        if (!grid_.inside(cx, cy)) continue;
        const VertexId corner = grid_.id(cx, cy);
        if (visits_[corner] > 0 && flags_[corner] == 0) return true;
    }
    return false;
}

void CellClosingRun::tryClose(VertexId v) {
    if (v == kNoVertex || !closable(v)) return;
    flags_[v] |= kClosed;
    ++result_.closedCells;
}

void CellClosingRun::closeAround(VertexId entered) {
    if (!options_.closeCells) return;
    const int x = grid_.x(entered), y = grid_.y(entered);
    for (int d = 0; d < 4; ++d) tryClose(step(entered, d));  // (a) neighbouring cells
    for (int d = 0; d < 4; ++d) {                            // (b) corner cells: NE, SE, SW, NW
        const int e = (d + 1) % 4;
        const int cx = x + kDx[d] + kDx[e], cy = y + kDy[d] + kDy[e];
        if (grid_.inside(cx, cy)) tryClose(grid_.id(cx, cy));
    }
    for (int d = 0; d < 4; ++d) tryClose(step(entered, d));  // (c) neighbouring cells again
}

VertexId CellClosingRun::choose(int& direction) {
    std::array<int, 4> order{};
    switch (options_.preference) {
        case Preference::RightFrontLeftBack:
            order = {(heading_ + 1) % 4, heading_, (heading_ + 3) % 4, (heading_ + 2) % 4};
            break;
        case Preference::NorthSouthWestEast:
        case Preference::Random:
            order = {kNorth, kSouth, kWest, kEast};
            break;
    }
    std::array<int, 4> ties{};
    int tieCount = 0;
    std::uint32_t least = 0;
    for (int d : order) {
        const VertexId n = step(current_, d);
        if (n == kNoVertex || flags_[n] != 0) continue;
        if (tieCount == 0 || visits_[n] < least) {
            least = visits_[n];
            tieCount = 0;
        }
        if (visits_[n] == least) ties[tieCount++] = d;
    }
    if (tieCount == 0) return kNoVertex;
    int pick = 0;
    if (options_.preference == Preference::Random && tieCount > 1)
        pick = std::uniform_int_distribution<int>(0, tieCount - 1)(rng_);
    direction = ties[pick];
    return step(current_, direction);
}

bool CellClosingRun::trapped() const {
    // Search the open visited cells connected to the robot for one that borders an unknown cell.
    std::vector<std::uint8_t> seen(visits_.size(), 0);
    std::vector<VertexId> queue{current_};
    seen[current_] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        for (int d = 0; d < 4; ++d) {
            const VertexId n = step(queue[head], d);
            if (n == kNoVertex || seen[n] || flags_[n] != 0) continue;
            if (visits_[n] == 0) return false;
            seen[n] = 1;
            queue.push_back(n);
        }
    }
    return true;
}

void CellClosingRun::enter(VertexId v, int direction) {
    current_ = v;
    heading_ = direction;
    ++result_.moves;
    result_.trajectory.push_back(v);
    if (visits_[v] == 0) {
        // Rule 1: the doors to unknown cells become unexplored, those to visited cells explored.
        // "A door that leads to an unvisited cell" is read as one to a cell of unknown status: a
        // door to a cell already known unreachable is not an unexplored door (rule 2 has already
        // settled its doors), so it is not counted.
        for (int d = 0; d < 4; ++d) {
            const VertexId n = step(v, d);
            if (n == kNoVertex) continue;
            if (visits_[n] > 0)
                --doors_;
            else if (unknown(n))
                ++doors_;
        }
        ++result_.covered;
        idleMoves_ = 0;
    } else {
        ++idleMoves_;
    }
    ++visits_[v];
    closeAround(v);
}

void CellClosingRun::markUnreachable(VertexId v) {
    // Rule 2, for a cell of unknown status. A visited cell can only fail to be entered when an edge
    // (not a cell) is blocked; its doors were never unexplored doors, so the counter stays.
    if (visits_[v] == 0)
        for (int d = 0; d < 4; ++d) {
            const VertexId n = step(v, d);
            if (n != kNoVertex && visits_[n] > 0) --doors_;
        }
    flags_[v] |= kUnreachable;
    ++result_.unreachableCells;
    idleMoves_ = 0;
}

CellClosingResult CellClosingRun::run() {
    const auto begin = Clock::now();
    Clock::duration inSensor{0};

    visits_[current_] = 1;
    result_.covered = 1;
    result_.trajectory.push_back(current_);
    for (int d = 0; d < 4; ++d)
        if (step(current_, d) != kNoVertex) ++doors_;
    closeAround(current_);
    notify();

    for (;;) {
        if (doors_ == 0) {
            result_.stop = CellClosingStop::DoorsExhausted;
            break;
        }
        if (options_.shouldStop && options_.shouldStop()) {
            result_.stopped = true;
            result_.stop = CellClosingStop::Interrupted;
            break;
        }
        int direction = kNorth;
        const VertexId target = choose(direction);
        if (target == kNoVertex) {
            result_.stop = CellClosingStop::NoCandidate;
            break;
        }
        // Under the thesis's assumption the counter proves progress; the check below only guards
        // against wandering forever when it is false (cut edges) or closing cut the robot off.
        if (idleMoves_ >= std::max<std::uint64_t>(result_.covered, 16)) {
            if (trapped()) {
                result_.stop = CellClosingStop::Trapped;
                break;
            }
            idleMoves_ = 0;
        }

        const auto before = Clock::now();
        const bool ok = sensor_.tryMove(current_, target);
        inSensor += Clock::now() - before;

        if (options_.logAttempts) result_.attempts.push_back({current_, target, ok});
        if (ok) {
            enter(target, direction);
            if (options_.progress) options_.progress->moves.fetch_add(1, std::memory_order_relaxed);
        } else {
            ++result_.failedMoves;
            markUnreachable(target);
            if (options_.progress) options_.progress->failedMoves.fetch_add(1, std::memory_order_relaxed);
        }
        notify();
    }

    result_.unexploredDoors = doors_;
    result_.planSeconds = std::chrono::duration<double>(Clock::now() - begin - inSensor).count();
    return std::move(result_);
}

}  // namespace

CellClosingResult runCellClosing(const GridGraph& grid, Sensor& sensor, VertexId start,
                                 const CellClosingOptions& options) {
    if (!grid.isVertex(start))
        throw std::invalid_argument("runCellClosing: start " + std::to_string(start) + " is not a cell of the " +
                                    std::to_string(grid.width()) + " x " + std::to_string(grid.height()) + " grid");
    return CellClosingRun(grid, sensor, start, options).run();
}

Parsed<Preference> parsePreference(const std::string& name) {
    constexpr Preference kAll[] = {Preference::RightFrontLeftBack, Preference::NorthSouthWestEast, Preference::Random};
    std::string expected;
    for (std::size_t i = 0; i < std::size(kAll); ++i) {
        const std::string full = toString(kAll[i]);
        std::string compact = full;
        compact.erase(std::remove(compact.begin(), compact.end(), '-'), compact.end());
        if (name == full || name == compact) return Parsed<Preference>::read(kAll[i]);
        expected += (i == 0 ? "" : i + 1 == std::size(kAll) ? " or " : ", ") + full;
    }
    return Parsed<Preference>::refused("unknown cell-closing preference scheme '" + name + "' (expected " + expected +
                                       ")");
}

const char* toString(Preference preference) {
    switch (preference) {
        case Preference::RightFrontLeftBack:
            return "r-f-l-b";
        case Preference::NorthSouthWestEast:
            return "n-s-w-e";
        case Preference::Random:
            return "random";
    }
    return "?";
}

const char* toString(CellClosingStop stop) {
    switch (stop) {
        case CellClosingStop::DoorsExhausted:
            return "doors-exhausted";
        case CellClosingStop::NoCandidate:
            return "no-candidate";
        case CellClosingStop::Trapped:
            return "trapped";
        case CellClosingStop::Interrupted:
            return "interrupted";
    }
    return "?";
}

}  // namespace sensorplan
