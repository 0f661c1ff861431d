#pragma once
/// @file Layer 1's Halt (thesis fig. 3-1): stop on contact, then move away along the force.
#include <optional>

#include <Eigen/Core>

#include "sensorplan/reactive/Calcforce.h"

namespace sensorplan {

/// Halt's outputs for one control step.
struct HaltOutput {
    /// True on the step a contact is felt: the motors are inhibited at once (the arm does not move
    /// this step, whatever any layer asks).
    bool halt = false;
    /// The heading to move away on ("send a heading for the arm to move away"): the force direction
    /// felt at the last contact, for the retreat's steps after it; none otherwise.
    std::optional<Eigen::Vector2d> away;
};

/// Halt (ch. 3.2.1): "If contact with an obstacle occurs, then the robot arm will halt, then move away".
/// Input: Calcforce's Force. The first step of a contact halts the arm for that step and starts a
/// retreat of retreatSteps steps along the contact's force direction (away from the obstacle). A
/// contact felt during the retreat (the arm is still pressed, or meets something else on the way)
/// does not halt again, which would hold the arm pressed for ever: it turns the retreat along the
/// force now felt. Nor does a contact that outlasts the retreat (the motors could not move the arm
/// away, e.g. at the end of its reach); Deciding then pushes it off along the force. Halt halts
/// again at the next contact after a step free of contact.
class Halt {
  public:
    /// @param retreatSteps >= 1 control steps of moving away after a contact. @throws std::invalid_argument for 0.
    explicit Halt(int retreatSteps);

    HaltOutput step(const Force& force);
    /// True while a retreat is under way (the step after a contact up to retreatSteps steps later).
    bool retreating() const { return remaining_ > 0; }
    /// Contacts felt since construction (each lasting contact once).
    long contacts() const { return contacts_; }

  private:
    int retreatSteps_;
    int remaining_ = 0;
    bool touching_ = false;  // the last step felt a contact
    long contacts_ = 0;
    Eigen::Vector2d away_ = Eigen::Vector2d::Zero();
};

}  // namespace sensorplan
