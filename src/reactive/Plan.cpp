#include "sensorplan/reactive/Plan.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sensorplan/core/Text.h"
#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan {

namespace {

// A waypoint is recorded when the tool is this fraction of a step from the last one: the way back
// then has one waypoint per step moved.
constexpr double kWaypointSpacing = 0.5;

/// The cell-closing run's sensor: each move is carried out by the caller's function.
class MoveSensor : public Sensor {
  public:
    explicit MoveSensor(const std::function<bool(std::size_t, std::size_t)>& move) : move_(move) {}
    bool tryMove(VertexId from, VertexId to) override {
        return move_(static_cast<std::size_t>(from), static_cast<std::size_t>(to));
    }

  private:
    const std::function<bool(std::size_t, std::size_t)>& move_;
};

}  // namespace

Plan::Plan(const TaskGrid& grid, PlanOptions options) : grid_(grid), options_(std::move(options)) {
    if (!std::isfinite(options_.budgetCells) || options_.budgetCells < 1.5)
        throw std::invalid_argument("Plan: budgetCells " + formatNumber(options_.budgetCells) + ", must be >= 1.5");
    if (!std::isfinite(options_.arrivalTolerance) || options_.arrivalTolerance <= 0.0)
        throw std::invalid_argument("Plan: arrivalTolerance " + formatNumber(options_.arrivalTolerance) +
                                    " m, must be > 0");
}

std::size_t Plan::plannerVertex(std::size_t cell) const {
    // An involution: the same mirror takes a planner vertex back to its cell.
    const auto w = static_cast<std::size_t>(grid_.width());
    return cell - cell % w + (w - 1 - cell % w);
}

CellClosingResult Plan::run(std::size_t start, const std::function<bool(std::size_t, std::size_t)>& move,
                            const std::function<bool()>& shouldStop) {
    // The planner's grid is the task grid mirrored in x. GridGraph's compass turns clockwise N, E,
    // S, W with north = y - 1 and east = x + 1 as a map file prints them (y down), but the task grid's
    // y grows with physical y (seen from above, x to the right, y up), where that order turns
    // counterclockwise: unmirrored, the planner's "right" (heading + 1) was a physical left turn.
    // Mirrored in x, north stays physical -y and east becomes physical -x, so r-f-l-b is
    // right-front-left-back on the plane; the run still starts heading physical -y.
    const GridGraph graph(grid_.width(), grid_.height());
    const std::size_t cells = grid_.cellCount();
    if (start >= cells)
        throw std::invalid_argument("Plan::run: start cell " + std::to_string(start) + " is outside the " +
                                    std::to_string(cells) + "-cell task grid");
    const std::function<bool(std::size_t, std::size_t)> flipped = [&](std::size_t from, std::size_t to) {
        return move(plannerVertex(from), plannerVertex(to));
    };
    MoveSensor sensor(flipped);
    CellClosingOptions o;
    o.preference = options_.preference;
    o.seed = options_.seed;
    o.closeCells = options_.closeCells;
    o.shouldStop = shouldStop;
    if (options_.observer) {
        // The observer sees task-grid cells, as every caller of Plan does.
        std::vector<std::uint32_t> visits(cells);
        std::vector<std::uint8_t> flags(cells);
        o.observer = [&, visits, flags](const CellClosingView& v) mutable {
            for (std::size_t c = 0; c < cells; ++c) {
                const auto p = static_cast<VertexId>(plannerVertex(c));
                visits[c] = v.visits(p);
                flags[c] = static_cast<std::uint8_t>((v.unreachable(p) ? CellClosingView::kUnreachableFlag : 0) |
                                                     (v.closed(p) ? CellClosingView::kClosedFlag : 0));
            }
            options_.observer(
                CellClosingView(visits, flags, static_cast<VertexId>(plannerVertex(v.current())), v.unexploredDoors()));
        };
    }
    CellClosingResult r = runCellClosing(graph, sensor, static_cast<VertexId>(plannerVertex(start)), o);
    for (std::size_t i = 0; i < r.trajectory.size(); ++i)
        r.trajectory.set(i, static_cast<VertexId>(plannerVertex(static_cast<std::size_t>(r.trajectory[i]))));
    for (Attempt& a : r.attempts) {
        a.from = static_cast<VertexId>(plannerVertex(static_cast<std::size_t>(a.from)));
        a.to = static_cast<VertexId>(plannerVertex(static_cast<std::size_t>(a.to)));
    }
    return r;
}

void Plan::goTo(std::size_t cell, const Eigen::Vector2d& tool) {
    target_ = grid_.center(cell);
    last_ = tool;
    attemptLength_ = 0.0;
    way_.assign(1, tool);
    state_ = PlanState::Moving;
}

void Plan::giveUp() {
    state_ = PlanState::Returning;
}

void Plan::refused() {
    if (state_ == PlanState::Moving) giveUp();
}

std::optional<Eigen::Vector2d> Plan::step(const Eigen::Vector2d& tool, const Force& force, double stepLength) {
    if (!(stepLength > 0.0)) throw std::invalid_argument("Plan::step: stepLength must be > 0");
    attemptLength_ += (tool - last_).norm();
    last_ = tool;
    const auto toward = [&](const Eigen::Vector2d& goal) {
        const Eigen::Vector2d d = goal - tool;
        return Eigen::Vector2d(d / std::max(stepLength, d.norm()));
    };
    switch (state_) {
        case PlanState::Idle:
        case PlanState::Arrived:
        case PlanState::Returned:
            return std::nullopt;
        case PlanState::Moving:
            if ((target_ - tool).norm() <= options_.arrivalTolerance && !force.contact) {
                state_ = PlanState::Arrived;
                return std::nullopt;
            }
            if (!force.contact && (tool - way_.back()).norm() >= kWaypointSpacing * stepLength) way_.push_back(tool);
            if (attemptLength_ > options_.budgetCells * grid_.cellSize()) {
                giveUp();
            } else {
                return toward(target_);
            }
            [[fallthrough]];
        case PlanState::Returning:
            // Retrace the contact-free way back; its first point is where the attempt began.
            while (way_.size() > 1 && (way_.back() - tool).norm() <= options_.arrivalTolerance) way_.pop_back();
            if ((way_.front() - tool).norm() <= options_.arrivalTolerance) {
                state_ = PlanState::Returned;
                return std::nullopt;
            }
            return toward(way_.back());
    }
    return std::nullopt;
}

}  // namespace sensorplan
