#pragma once
/// @file The arm's force sensor of the OMPL planners, simulated by the space's motion validator.
#include <atomic>
#include <cstdint>

#include <ompl/base/SpaceInformation.h>

#include "VertexStates.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan {

/// A trial motion is an OMPL motion check between the states of two vertices. Where the space's
/// interpolation is not symmetric the motion must be valid both ways, so that the undirected edge
/// the agents learn is true in either direction.
class MotionSensor final : public Sensor {
  public:
    MotionSensor(VertexStates& states, const ompl::base::SpaceInformationPtr& si, bool symmetric,
                 std::atomic<std::uint64_t>& checks)
        : states_(states), si_(si), symmetric_(symmetric), checks_(checks) {}
    bool tryMove(VertexId from, VertexId to) override {
        ompl::base::State* a = states_(from);
        ompl::base::State* b = states_(to);
        ++checks_;
        if (!si_->checkMotion(a, b)) return false;
        if (symmetric_) return true;
        ++checks_;
        return si_->checkMotion(b, a);
    }

  private:
    VertexStates& states_;
    const ompl::base::SpaceInformationPtr& si_;
    bool symmetric_;
    std::atomic<std::uint64_t>& checks_;
};

/// True when @p space and every subspace interpolate the same way in both directions.
inline bool symmetricInterpolation(const ompl::base::StateSpace* space) {
    if (!space->hasSymmetricInterpolate()) return false;
    if (space->isCompound()) {
        const auto* compound = space->as<ompl::base::CompoundStateSpace>();
        for (unsigned i = 0; i < compound->getSubspaceCount(); ++i)
            if (!symmetricInterpolation(compound->getSubspace(i).get())) return false;
    }
    return true;
}

}  // namespace sensorplan
