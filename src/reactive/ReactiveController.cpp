#include "sensorplan/reactive/ReactiveController.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "SceneCheck.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/reactive/Calcforce.h"
#include "sensorplan/reactive/Deciding.h"
#include "sensorplan/reactive/Halt.h"
#include "sensorplan/reactive/Suppressor.h"
#include "sensorplan/reactive/ToolMotion.h"
#include "sensorplan/reactive/Wander.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan {

namespace {

// maxSteps 0: this many cell sizes of travel per task cell. Complete coverage of a grid costs a few
// moves per cell (a cell-closing run enters few cells more than twice), failed attempts a few cell
// sizes each; twenty per cell leaves room for every run that ends by itself.
constexpr double kDefaultTravelPerCell = 20.0;
// The drawn path keeps a point each time the tool has moved this fraction of a cell.
constexpr double kPathSpacing = 0.1;

int stepsFor(double metres, double stepLength) {
    return std::max(1, static_cast<int>(std::ceil(metres / stepLength - 1e-9)));
}

void check(bool ok, const char* field, double value, const char* range) {
    if (!ok)
        throw std::invalid_argument(std::string("ReactiveOptions: ") + field + " " + formatNumber(value) +
                                    ", must be " + range);
}

const char* terminationName(CellClosingStop stop) {
    switch (stop) {
        case CellClosingStop::DoorsExhausted:
            return "doors";
        case CellClosingStop::NoCandidate:
            return "no-candidate";
        case CellClosingStop::Trapped:
            return "trapped";
        case CellClosingStop::Interrupted:
            return "steps";
    }
    return "?";
}

}  // namespace

void validate(const ReactiveOptions& o) {
    const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
    check(positive(o.controlRate), "controlRate", o.controlRate, "> 0 Hz");
    check(positive(o.speed), "speed", o.speed, "> 0 m/s");
    check(positive(o.threshold), "threshold", o.threshold, "> 0 N");
    check(positive(o.sensor.stiffness), "sensor.stiffness", o.sensor.stiffness, "> 0 N/m");
    check(std::isfinite(o.sensor.noise) && o.sensor.noise >= 0.0, "sensor.noise", o.sensor.noise, ">= 0 N");
    check(positive(o.retreat), "retreat", o.retreat, "> 0 m");
    check(positive(o.slideMemory), "slideMemory", o.slideMemory, "> 0 m");
    check(positive(o.wanderPeriod), "wanderPeriod", o.wanderPeriod, "> 0 s");
    check(o.layers >= 1 && o.layers <= 3, "layers", o.layers, "1, 2 or 3");
}

struct ReactiveController::Impl {
    const Scene& scene;
    ReactiveOptions o;
    double stepLength;
    ToolMotion motion;
    ForceSensor sensor;
    Calcforce calcforce;
    Halt halt;
    Wander wander;
    Deciding deciding;
    Plan plan;
    Suppressor<Eigen::Vector2d> planOverWander;     // layer 3 over layer 2, at Deciding's heading input
    Suppressor<Eigen::Vector2d> decidingOverAvoid;  // layer 2 over layer 1, at the motors
    Suppressor<Eigen::Vector2d> retraceOverAll;     // layer 3's way back over layers 1 and 2, at the motors
    Eigen::Vector4d q;
    Eigen::Vector2d tool;
    Eigen::Vector2d drawn;  // the tool path's last point
    std::uint64_t maxSteps;
    ReactiveResult result;
    bool ran = false;

    Impl(const Scene& s, ReactiveOptions options, const Eigen::Vector4d& start)
        : scene(s),
          o(std::move(options)),
          stepLength(o.speed / o.controlRate),
          motion(*s.scaraArm(), start),
          sensor(s.world(), o.sensor),
          calcforce(o.threshold),
          halt(stepsFor(o.retreat, stepLength)),
          wander(o.seed, std::max(1, static_cast<int>(std::lround(o.wanderPeriod * o.controlRate)))),
          deciding(stepsFor(o.slideMemory, stepLength)),
          plan(s.taskGrid(), o.plan),
          q(start),
          tool(motion.tool(start)),
          drawn(tool) {
        const TaskGrid& g = s.taskGrid();
        maxSteps = o.maxSteps > 0 ? o.maxSteps
                                  : static_cast<std::uint64_t>(
                                        std::ceil(kDefaultTravelPerCell * g.cellCount() * g.cellSize() / stepLength));
    }

    /// One control step of every layer (fig. 3-1).
    void tick() {
        const ForceReading reading = sensor.read(q);
        // Layer 1: Avoid.
        const Force force = calcforce.step(reading.force);
        const HaltOutput stop = halt.step(force);
        if (stop.halt) {
            ++result.contacts;
            result.contactPoints.push_back(tool);
        }
        // Layers 2 and 3: Wander's heading, suppressed by Plan's, combined with the force by Deciding.
        const std::optional<Eigen::Vector2d> wandering =
            o.layers >= 2 ? std::optional<Eigen::Vector2d>(wander.step()) : std::nullopt;
        const std::optional<Eigen::Vector2d> planned =
            o.layers >= 3 ? plan.step(tool, force, stepLength) : std::nullopt;
        const std::optional<Eigen::Vector2d> heading = planOverWander.step(wandering, planned);
        const std::optional<Eigen::Vector2d> decided =
            o.layers >= 2 ? deciding.step(heading, force, stop) : std::nullopt;
        // Deciding's heading suppresses Halt's away heading; Plan's way back after a given-up move
        // (positions known free and within reach) suppresses both; Halt's halt inhibits the motors.
        const std::optional<Eigen::Vector2d> retrace = plan.state() == PlanState::Returning ? planned : std::nullopt;
        const std::optional<Eigen::Vector2d> motor =
            retraceOverAll.step(decidingOverAvoid.step(stop.away, decided), retrace);
        ++result.controlSteps;
        if (stop.halt || !motor || motor->squaredNorm() == 0.0) return;
        const Eigen::Vector2d next = tool + stepLength * *motor;
        const std::optional<Eigen::Vector4d> joints = motion.solve(next);
        if (!joints) {
            plan.refused();
            return;
        }
        result.pathLength += (next - tool).norm();
        q = *joints;
        tool = next;
        if ((tool - drawn).norm() >= kPathSpacing * scene.taskGrid().cellSize()) {
            result.toolPath.push_back(tool);
            drawn = tool;
        }
    }

    bool outOfSteps() const { return result.controlSteps >= maxSteps; }

    /// Drives the tool to @p cell's centre through the layers. @return whether it arrived.
    bool moveTo(std::size_t cell) {
        if (!motion.solve(scene.taskGrid().center(cell))) return false;  // outside the arm's workspace
        deciding.reset();
        plan.goTo(cell, tool);
        while ((plan.state() == PlanState::Moving || plan.state() == PlanState::Returning) && !outOfSteps()) tick();
        if (result.toolPath.back() != tool) {
            result.toolPath.push_back(tool);
            drawn = tool;
        }
        return plan.state() == PlanState::Arrived;
    }

    /// A move of Plan's: moveTo() and its record.
    bool planMove(std::size_t from, std::size_t to) {
        const bool ok = moveTo(to);
        result.moves.push_back({from, to, ok, result.toolPath.size(), q});
        return ok;
    }

    void countVisitsFromPath(const TaskGrid& g) {
        std::optional<std::size_t> last;
        for (const Eigen::Vector2d& p : result.toolPath) {
            const std::optional<std::size_t> c = g.cellOf(p);
            if (c && c != last) ++result.visits[*c];
            last = c;
        }
    }

    ReactiveResult run() {
        if (ran) throw std::logic_error("ReactiveController::run: may be called once");
        ran = true;
        const TaskGrid& g = scene.taskGrid();
        result.startConfiguration = q;
        result.visits.assign(g.cellCount(), 0);
        result.toolPath.push_back(tool);
        result.startCell = *g.cellOf(tool);
        if (o.layers < 3) {
            while (!outOfSteps()) tick();
            result.terminatedBy = "layers";
            if (result.toolPath.back() != tool) result.toolPath.push_back(tool);
            countVisitsFromPath(g);
        } else {
            if (!moveTo(result.startCell))
                throw InputError(scene.path() + ": start: the tool cannot reach the centre of its start cell " +
                                 g.describe(result.startCell) + " from the start");
            result.startPathEnd = result.toolPath.size();
            result.plan = plan.run(
                result.startCell, [this](std::size_t from, std::size_t to) { return planMove(from, to); },
                [this] { return outOfSteps(); });
            result.terminatedBy = terminationName(result.plan.stop);
            for (VertexId v : result.plan.trajectory) ++result.visits[v];
        }
        for (std::uint32_t v : result.visits) {
            result.coveredCells += v > 0 ? 1 : 0;
            result.maxVisits = std::max(result.maxVisits, v);
        }
        result.endCell = g.cellOf(tool).value_or(result.startCell);
        result.endConfiguration = q;
        result.wanderSuppressed = planOverWander.suppressed();
        result.avoidSuppressed = decidingOverAvoid.suppressed();
        return std::move(result);
    }
};

ReactiveController::ReactiveController(const Scene& scene, ReactiveOptions options) {
    validate(options);
    const Eigen::Vector4d start = checkReactiveScene(scene);
    impl_ = std::make_unique<Impl>(scene, std::move(options), start);
}

ReactiveController::~ReactiveController() = default;
ReactiveController::ReactiveController(ReactiveController&&) noexcept = default;

ReactiveResult ReactiveController::run() {
    return impl_->run();
}

}  // namespace sensorplan
