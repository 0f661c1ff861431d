#include "sensorplan/reactive/Plan.h"

#include <cmath>
#include <stdexcept>
#include <string>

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

CellClosingResult Plan::run(std::size_t start, const std::function<bool(std::size_t, std::size_t)>& move,
                            const std::function<bool()>& shouldStop) {
    // The task grid's cell index y * width + x is the GridGraph vertex of the same cell.
    const GridGraph graph(grid_.width(), grid_.height());
    MoveSensor sensor(move);
    CellClosingOptions o;
    o.preference = options_.preference;
    o.seed = options_.seed;
    o.closeCells = options_.closeCells;
    o.observer = options_.observer;
    o.shouldStop = shouldStop;
    return runCellClosing(graph, sensor, static_cast<VertexId>(start), o);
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
