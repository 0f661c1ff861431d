#pragma once
/// @file Layer 2's Deciding (thesis fig. 3-1): a heading combined with Calcforce's force.
#include <optional>

#include <Eigen/Core>

#include "sensorplan/reactive/Calcforce.h"
#include "sensorplan/reactive/Halt.h"

namespace sensorplan {

/// Deciding (ch. 3.2.2): "takes result of Calcforce and combines with the heading from Wander to
/// produce a modified heading". Inputs: a heading (Wander's, or Plan's where Plan suppresses Wander),
/// Calcforce's Force and Halt's output. Output: the modified heading, or none when the input heading
/// is none.
///
/// - While Halt retreats, the output is Halt's away heading (the retreat is not overridden).
/// - A contact's force direction is remembered as a surface normal for memorySteps steps (a force
///   below the threshold is not: it cannot be told from the sensor's noise). While one is remembered,
///   the heading's part into the surface is removed, so the arm slides along the obstacle instead of
///   pressing on it again; a heading straight into the surface becomes the tangent on the side first
///   chosen for that surface (counter-clockwise unless the heading leaned the other way). Without this
///   memory, halt and retreat alone would bounce the arm on one spot for ever.
/// - A contact felt outside Halt's retreat (it could not move the arm away, e.g. at the end of the
///   arm's reach) adds the surface normal to that heading: the arm slides off the surface.
class Deciding {
  public:
    /// @param memorySteps >= 1. @throws std::invalid_argument for 0.
    explicit Deciding(int memorySteps);

    std::optional<Eigen::Vector2d> step(const std::optional<Eigen::Vector2d>& heading, const Force& force,
                                        const HaltOutput& halt);
    /// True while a surface normal is remembered.
    bool sliding() const { return memory_ > 0; }
    /// Forgets the remembered surface (a new motion starts).
    void reset();

  private:
    int memorySteps_;
    int memory_ = 0;
    int side_ = 0;  // +1: tangent counter-clockwise of the normal, -1: clockwise, 0: not chosen yet
    Eigen::Vector2d normal_ = Eigen::Vector2d::Zero();
};

}  // namespace sensorplan
