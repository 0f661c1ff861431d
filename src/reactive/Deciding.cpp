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
    const double length = heading->norm();
    const double into = heading->dot(normal_);
    Eigen::Vector2d out = *heading;
    if (into < 0.0) {
        const Eigen::Vector2d ccw(-normal_.y(), normal_.x());
        if (side_ == 0) side_ = heading->dot(ccw) < 0.0 ? -1 : 1;
        out = *heading - into * normal_;
        // Straight into the surface, or leaning to the side not chosen: slide along the chosen tangent.
        out = out.dot(ccw) * side_ <= 1e-9 * length ? Eigen::Vector2d(ccw * side_ * length)
                                                    : Eigen::Vector2d(out.normalized() * length);
    }
    // Still pressed after Halt's retreat (the arm could not move away): off the surface as well.
    if (force.contact) {
        const double speed = length > 0.0 ? length : 1.0;
        out = (out.squaredNorm() > 0.0 ? Eigen::Vector2d(out.normalized()) : Eigen::Vector2d::Zero()) + normal_;
        return Eigen::Vector2d(out.normalized() * speed);
    }
    return out;
}

}  // namespace sensorplan
