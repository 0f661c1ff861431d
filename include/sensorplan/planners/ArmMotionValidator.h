#pragma once
/// @file OMPL's motion validator over the FCL world: CollisionWorld::motionFree, the one definition of
/// a free motion. Part of sensorplan::arm (FCL), not sensorplan::planners, although it sits with the
/// planners' headers.
#include <memory>
#include <utility>

#include <ompl/base/MotionValidator.h>

#include "sensorplan/planners/JointSpaceMapping.h"

namespace sensorplan {

class CollisionWorld;  // sensorplan/collision/CollisionWorld.h (FCL), for those who check against it

/// A motion between two states is valid when both are inside the space's bounds and the straight
/// joint-space motion between their joint vectors is free at @p resolution
/// (CollisionWorld::motionFree: every joint moves at most resolution between checked states, both
/// ends checked, continuous joints the short way round). makeOmplScene installs it, so OMPL's
/// planners, `benchmark`'s SensorBasedPlanner and the CLI's direct agent runs (ArmSensor) check the
/// same configurations for the same motion. Valid and invalid motions are counted as OMPL's
/// validators count them (getValidMotionCount(), getInvalidMotionCount()).
class ArmMotionValidator : public ompl::base::MotionValidator {
  public:
    /// @throws ompl::Exception when the world has no arm, its joint count differs from the space's,
    ///         or @p resolution is not > 0.
    ArmMotionValidator(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const CollisionWorld> world,
                       double resolution);
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    /// The same states, walked from @p s1: on failure @p lastValid is the last free state of that
    /// sequence and its fraction of the motion (s1 and 0 when s1 itself is in contact or out of bounds).
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override;
    double resolution() const { return resolution_; }
    const CollisionWorld& world() const { return *world_; }

  private:
    std::shared_ptr<const CollisionWorld> world_;
    JointSpaceMapping mapping_;
    double resolution_;
};

}  // namespace sensorplan
