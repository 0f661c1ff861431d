#include "sensorplan/planners/ArmValidityChecker.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include "sensorplan/collision/CollisionWorld.h"

namespace sensorplan {

ArmValidityChecker::ArmValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                       std::shared_ptr<const CollisionWorld> world)
    : ompl::base::StateValidityChecker(si), world_(std::move(world)), mapping_(si->getStateSpace()) {
    if (!world_ || !world_->hasArm()) throw ompl::Exception("ArmValidityChecker: the collision world has no arm");
    if (static_cast<int>(world_->arm().dof()) != mapping_.dof())
        throw ompl::Exception("ArmValidityChecker: the arm has " + std::to_string(world_->arm().dof()) +
                              " joints but the state space has " + std::to_string(mapping_.dof()));
}

bool ArmValidityChecker::isValid(const ompl::base::State* state) const {
    ++checks_;
    if (!si_->satisfiesBounds(state)) return false;
    return world_->stateValid(mapping_.toVector(state));
}

}  // namespace sensorplan
