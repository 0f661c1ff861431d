#pragma once
/// @file The chapter 3 reactive controller: the subsumption layers of fig. 3-1 driving a SCARA by
/// force sensing alone over its task grid, as in the lab experiment of ch. 3.4.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sensorplan/reactive/ForceSensor.h"
#include "sensorplan/reactive/Plan.h"

namespace sensorplan {

class Scene;

/// The controller's tunables (units as named). Defaults: the reading of the thesis in docs/REACTIVE.md.
struct ReactiveOptions {
    double controlRate = 300.0;  ///< Hz, > 0: control steps per second (the lab sampled force and position at 300 Hz)
    double speed = 0.1;          ///< m/s, > 0: the tool's speed at full heading
    double threshold = 1.0;      ///< N, > 0: Calcforce's contact threshold (ch. 3.1, assumption 1)
    ForceSensorOptions sensor;   ///< stiffness, noise, noise seed
    double retreat = 0.005;      ///< m, > 0: how far Halt moves the tool away after a contact
    double slideMemory = 0.02;   ///< m, > 0: Deciding remembers a touched surface for this much travel
    double wanderPeriod = 0.5;   ///< s, > 0: Wander draws a new heading this often
    std::uint64_t seed = 1;      ///< Wander's (and a random preference scheme's) seed
    /// Layers running: 1 (Avoid), 2 (Avoid + Wander), 3 (all; the coverage run). 1 and 2 run
    /// maxSteps steps (no plan, so no termination of their own).
    int layers = 3;
    /// Control steps before the run is stopped (terminatedBy "steps"); 0: 2000 cell sizes of travel.
    std::uint64_t maxSteps = 0;
    PlanOptions plan;  ///< preference scheme, cell closing, attempt budget
};

/// One of Plan's moves, as the lower layers carried it out.
struct ReactiveMove {
    std::size_t from = 0, to = 0;  ///< task cells
    bool ok = false;               ///< the tool reached to's centre (else it came back to from's)
    std::size_t pathEnd = 0;       ///< ReactiveResult::toolPath's size when the move ended
    Eigen::Vector4d configuration = Eigen::Vector4d::Zero();  ///< the arm when the move ended
};

/// One reactive run.
struct ReactiveResult {
    std::vector<std::uint32_t> visits;  ///< per task cell: how often the tool entered it (start included)
    std::uint64_t coveredCells = 0;     ///< cells with visits > 0
    std::uint32_t maxVisits = 0;
    std::uint64_t contacts = 0;      ///< Halt's contacts (force above threshold)
    double pathLength = 0.0;         ///< m, the tool's path in the task plane
    std::uint64_t controlSteps = 0;  ///< steps run (at controlRate)
    /// "doors" (the unexplored-door counter reached 0), "no-candidate", "trapped" (see CellClosingStop),
    /// "steps" (maxSteps ran out), or "layers" (layers < 3: no plan to end the run).
    std::string terminatedBy;
    CellClosingResult plan;  ///< the cell-closing run: moves, failed moves, closed cells, trajectory of cells
    std::size_t startCell = 0;
    std::size_t endCell = 0;
    Eigen::Vector4d startConfiguration = Eigen::Vector4d::Zero();  ///< the scene's start
    Eigen::Vector4d endConfiguration = Eigen::Vector4d::Zero();
    /// The tool's (x, y) every time it has moved a tenth of a cell since the last entry, first and
    /// last position included: the path to draw.
    std::vector<Eigen::Vector2d> toolPath;
    std::vector<Eigen::Vector2d> contactPoints;  ///< where the tool was at each contact
    std::vector<ReactiveMove> moves;             ///< Plan's moves in order (layers 3 only)
    std::size_t startPathEnd = 0;                ///< toolPath's size once the tool stood on its start cell's centre
    std::uint64_t wanderSuppressed = 0;          ///< steps on which Plan's heading replaced Wander's
    std::uint64_t avoidSuppressed = 0;           ///< steps on which Deciding's heading replaced Halt's
};

/// The controller of fig. 3-1 over one scene. Every control step: the ForceSensor reads the force at
/// the arm's pose; layer 1: Calcforce turns it into a Force and Halt halts on contact, then heads
/// away; layer 2: Wander's random heading, suppressed by Plan's (layer 3) when Plan has one, goes
/// through Deciding with the Force; Deciding's heading suppresses Halt's; while Plan retraces the
/// way back from a given-up move (positions known free of contact and within reach), its heading
/// suppresses both, so that neither a contact nor the end of the arm's reach can trap the arm there;
/// Halt's halt inhibits the motors; ToolMotion moves the tool speed / controlRate along the heading through the IK.
/// Layer 3's Plan runs the cell-closing coverage of ch. 3.3 on the scene's task grid, one move per cell, until the
/// unexplored-door counter reaches zero.
///
/// The scene must be a SCARA (arm.type scara) whose only geometry is on its tool (ch. 3.1,
/// assumption 3) and whose start puts the tool over the task grid; obstacles are what the tool
/// touches. The start cell's centre must be reachable from the start.
class ReactiveController {
  public:
    /// @throws InputError naming the scene file and field for a scene that breaks the above;
    ///         std::invalid_argument for options out of range (the CLI checks its own values first).
    ReactiveController(const Scene& scene, ReactiveOptions options = {});
    ~ReactiveController();
    ReactiveController(ReactiveController&&) noexcept;
    ReactiveController& operator=(ReactiveController&&) = delete;

    /// Runs the layers from the scene's start. May be called once.
    /// @throws InputError when the tool cannot reach its start cell's centre.
    ReactiveResult run();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Checks @p options: every value finite and in its range. @throws std::invalid_argument naming the field and value.
void validate(const ReactiveOptions& options);

}  // namespace sensorplan
