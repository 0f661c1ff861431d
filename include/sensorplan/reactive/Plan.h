#pragma once
/// @file Layer 3's Plan (thesis fig. 3-1, ch. 3.2.3 and 3.3): which cell next, when to stop, and the
/// heading toward the chosen cell.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sensorplan/cspace/TaskGrid.h"
#include "sensorplan/reactive/Calcforce.h"
#include "sensorplan/search/CellClosingCoverage.h"

namespace sensorplan {

/// Plan's tunables.
struct PlanOptions {
    Preference preference = Preference::RightFrontLeftBack;  ///< the thesis's fig. 3-4 used r-f-l-b
    bool closeCells = true;                                  ///< closing criteria 1 and 2 (ch. 3.3.2)
    std::uint64_t seed = 1;                                  ///< for Preference::Random
    /// An attempt to reach a cell is given up when the tool has travelled this many cell sizes
    /// since it set out (>= 1.5): the cell is then unreachable (ch. 3.3.1's assumption).
    double budgetCells = 2.5;
    /// m, > 0: the tool has arrived when it is this close to the cell's centre.
    double arrivalTolerance = 1e-4;
    /// Passed to the cell-closing run (tests, pictures).
    std::function<void(const CellClosingView&)> observer;
};

/// Where Plan's current motion stands.
enum class PlanState {
    Idle,       ///< no target
    Moving,     ///< heading for the target cell's centre
    Arrived,    ///< the target's centre is reached: the move succeeded
    Returning,  ///< the attempt was given up: retracing the way back to where it began
    Returned,   ///< back where the attempt began: the move failed
};

/// Plan (ch. 3.2.3): the layer that "generates decision sequences based on the environmental
/// situation". Two halves:
///
/// - The decisions: run() is the cell-closing coverage of ch. 3.3 (runCellClosing: least-visited
///   admissible neighbour, the preference scheme, closing criteria 1 and 2, termination when the
///   unexplored-door counter reaches zero) on the task grid, each move carried out by @p move,
///   which drives the arm through the lower layers until this Plan reports Arrived or Returned.
/// - The behaviour, once per control step: step() takes the tool position (the encoders) and
///   Calcforce's Force and outputs the heading toward the target cell's centre (its length <= 1,
///   shorter in the last step so that the tool stops on the centre; it has arrived there only if it
///   feels no contact there). An attempt that has cost more
///   than budgetCells cell sizes of travel, or that the motors refuse (refused(): the tool left the
///   arm's reach), is given up: Plan then retraces the contact-free positions of the attempt back
///   to its beginning, and the move has failed.
class Plan {
  public:
    /// @throws std::invalid_argument for budgetCells < 1.5 or arrivalTolerance not > 0.
    Plan(const TaskGrid& grid, PlanOptions options = {});

    const TaskGrid& grid() const { return grid_; }
    const PlanOptions& options() const { return options_; }

    /// The cell-closing run from @p start; @p move(from, to) returns whether the arm reached @p to.
    /// @p shouldStop is polled before every move. Cells, the observer's view and the result's
    /// trajectory are task-grid cells; the planner runs on the grid mirrored in x, so that r-f-l-b
    /// turns right on the plane seen from above (x right, y up). The run starts heading physical -y.
    /// @throws std::invalid_argument for a bad start cell.
    CellClosingResult run(std::size_t start, const std::function<bool(std::size_t, std::size_t)>& move,
                          const std::function<bool()>& shouldStop = {});

    /// Starts a motion of the tool, now at @p tool, to the centre of @p cell.
    void goTo(std::size_t cell, const Eigen::Vector2d& tool);
    /// One control step: the heading toward the target (none when Idle, Arrived or Returned).
    /// @param stepLength m the motors move per step at full heading (> 0).
    std::optional<Eigen::Vector2d> step(const Eigen::Vector2d& tool, const Force& force, double stepLength);
    /// The motors refused the last step (out of reach): an attempt still Moving is given up.
    void refused();
    PlanState state() const { return state_; }
    /// m travelled since goTo().
    double attemptLength() const { return attemptLength_; }

    /// The planner's vertex of task-grid @p cell (x mirrored); the same map takes it back.
    std::size_t plannerVertex(std::size_t cell) const;

  private:
    void giveUp();

    TaskGrid grid_;
    PlanOptions options_;
    PlanState state_ = PlanState::Idle;
    Eigen::Vector2d target_ = Eigen::Vector2d::Zero();
    Eigen::Vector2d last_ = Eigen::Vector2d::Zero();
    double attemptLength_ = 0.0;
    std::vector<Eigen::Vector2d> way_;  // contact-free positions since goTo(), its start first
};

}  // namespace sensorplan
