#include "sensorplan/reactive/Wander.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sensorplan/core/Angles.h"

namespace sensorplan {

Wander::Wander(std::uint64_t seed, int period) : rng_(seed), period_(period) {
    if (period < 1) throw std::invalid_argument("Wander: period " + std::to_string(period) + ", must be >= 1");
}

Eigen::Vector2d Wander::step() {
    if (left_ == 0) {
        const double angle = std::uniform_real_distribution<double>(0.0, kTwoPi)(rng_);
        heading_ = Eigen::Vector2d(std::cos(angle), std::sin(angle));
        left_ = period_;
    }
    --left_;
    return heading_;
}

}  // namespace sensorplan
