#include "sensorplan/reactive/Deciding.h"

#include <stdexcept>
#include <string>

namespace sensorplan {

Deciding::Deciding(int memorySteps) : memorySteps_(memorySteps) {
    if (memorySteps < 1)
        throw std::invalid_argument("Deciding: memorySteps " + std::to_string(memorySteps) + ", must be >= 1");
}

void Deciding::reset() {
    memory_ = 0;
    side_ = 0;
    normal_.setZero();
}

std::optional<Eigen::Vector2d> Deciding::step(const std::optional<Eigen::Vector2d>& heading, const Force& force,
                                              const HaltOutput& halt) {
    if (force.contact) {
        if (memory_ == 0) side_ = 0;  // a new surface: choose its side afresh
        normal_ = force.direction;
        memory_ = memorySteps_;
    }
    if (!heading) return std::nullopt;
    if (halt.away) return halt.away;
    if (memory_ == 0) return heading;
    --memory_;
    const double into = heading->dot(normal_);
    if (into >= 0.0) return heading;  // already moving off the surface
    const double length = heading->norm();
    const Eigen::Vector2d ccw(-normal_.y(), normal_.x());
    if (side_ == 0) side_ = heading->dot(ccw) < 0.0 ? -1 : 1;
    Eigen::Vector2d along = *heading - into * normal_;
    // Straight into the surface, or leaning to the side not chosen: slide along the chosen tangent.
    if (along.dot(ccw) * side_ <= 1e-9 * length) along = ccw * side_;
    return Eigen::Vector2d(along.normalized() * length);
}

}  // namespace sensorplan
