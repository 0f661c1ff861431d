#include "sensorplan/planners/ArmMotionValidator.h"

#include <cmath>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include "sensorplan/collision/CollisionWorld.h"

namespace sensorplan {

ArmMotionValidator::ArmMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                       std::shared_ptr<const CollisionWorld> world, double resolution)
    : ompl::base::MotionValidator(si),
      world_(std::move(world)),
      mapping_(si->getStateSpace()),
      resolution_(resolution) {
    if (!world_ || !world_->hasArm()) throw ompl::Exception("ArmMotionValidator: the collision world has no arm");
    if (static_cast<int>(world_->arm().dof()) != mapping_.dof())
        throw ompl::Exception("ArmMotionValidator: the arm has " + std::to_string(world_->arm().dof()) +
                              " joints but the state space has " + std::to_string(mapping_.dof()));
    if (!(std::isfinite(resolution) && resolution > 0))
        throw ompl::Exception("ArmMotionValidator: the resolution must be positive, got " + std::to_string(resolution));
}

bool ArmMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const {
    const bool ok = si_->satisfiesBounds(s1) && si_->satisfiesBounds(s2) &&
                    world_->motionFree(mapping_.toVector(s1), mapping_.toVector(s2), resolution_);
    if (ok)
        ++valid_;
    else
        ++invalid_;
    return ok;
}

bool ArmMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                     std::pair<ompl::base::State*, double>& lastValid) const {
    MotionStop stop;
    bool ok = false;
    if (si_->satisfiesBounds(s1) && si_->satisfiesBounds(s2)) {
        ok = world_->motionFree(mapping_.toVector(s1), mapping_.toVector(s2), resolution_, &stop);
    } else {
        stop.lastFreeFraction = 0.0;
    }
    if (ok) {
        ++valid_;
        return true;
    }
    ++invalid_;
    lastValid.second = stop.lastFreeFraction;
    if (lastValid.first != nullptr) {
        if (stop.lastFree.size() > 0)
            mapping_.fromVector(stop.lastFree, lastValid.first);
        else
            si_->copyState(lastValid.first, s1);
    }
    return false;
}

}  // namespace sensorplan
