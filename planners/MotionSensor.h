#pragma once
/// @file The arm's force sensor of the OMPL planners, simulated by the space's motion validator.
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>

#include <ompl/base/SpaceInformation.h>

#include "VertexStates.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan {

/// A trial motion is an OMPL motion check between the states of two vertices, from -> to. With
/// @p bothWays (a space whose interpolation is not symmetric, searched with undirected knowledge)
/// the motion must be valid both ways, so that the undirected edge the agents learn is true in
/// either direction; without it (a symmetric space, or directed knowledge that keeps each
/// direction apart) it is checked in the direction travelled only. With a finite @p longest (a
/// car's lattice: CarLattice::longestMotion()) a motion longer than that in the space's distance
/// fails unchecked: it is not the short motion the edge stands for (a forward-only car backing up
/// drives a loop).
class MotionSensor final : public Sensor {
  public:
    MotionSensor(VertexStates& states, const ompl::base::SpaceInformationPtr& si, bool bothWays,
                 std::atomic<std::uint64_t>& checks, double longest = std::numeric_limits<double>::infinity())
        : states_(states), si_(si), bothWays_(bothWays), checks_(checks), longest_(longest) {}
    bool tryMove(VertexId from, VertexId to) override {
        ompl::base::State* a = states_(from);
        ompl::base::State* b = states_(to);
        if (std::isfinite(longest_) &&
            !(si_->distance(a, b) <= longest_ && (!bothWays_ || si_->distance(b, a) <= longest_)))
            return false;
        ++checks_;
        if (!si_->checkMotion(a, b)) return false;
        if (!bothWays_) return true;
        ++checks_;
        return si_->checkMotion(b, a);
    }

  private:
    VertexStates& states_;
    const ompl::base::SpaceInformationPtr& si_;
    bool bothWays_;
    std::atomic<std::uint64_t>& checks_;
    double longest_;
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
