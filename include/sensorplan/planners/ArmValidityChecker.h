#pragma once
/// @file An OMPL state validity checker over the FCL world, shared by OMPL's planners and ours.
/// Part of sensorplan::arm (FCL), not sensorplan::planners, although it sits with the planners' headers.
#include <atomic>
#include <cstdint>
#include <memory>

#include <ompl/base/StateValidityChecker.h>

#include "sensorplan/planners/JointSpaceMapping.h"

namespace sensorplan {

class CollisionWorld;  // sensorplan/collision/CollisionWorld.h (FCL), for those who check against it

/// A state is valid when no link of the arm touches an obstacle (CollisionWorld::stateValid) and
/// the joints are inside the space's bounds: the states OMPL's planners sample or connect. Motions
/// are the ArmMotionValidator's (CollisionWorld::motionFree), which does not ask this checker;
/// stateChecks() counts this checker's calls only (the world's counters count every check).
class ArmValidityChecker : public ompl::base::StateValidityChecker {
  public:
    /// @throws ompl::Exception when the world has no arm or its joint count differs from the space's.
    ArmValidityChecker(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const CollisionWorld> world);

    bool isValid(const ompl::base::State* state) const override;

    std::uint64_t stateChecks() const { return checks_.load(); }
    void resetStateChecks() { checks_ = 0; }
    const CollisionWorld& world() const { return *world_; }

  private:
    std::shared_ptr<const CollisionWorld> world_;
    JointSpaceMapping mapping_;
    mutable std::atomic<std::uint64_t> checks_{0};
};

}  // namespace sensorplan
