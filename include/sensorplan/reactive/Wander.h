#pragma once
/// @file Layer 2's Wander (thesis fig. 3-1): a random heading.
#include <cstdint>
#include <random>

#include <Eigen/Core>

namespace sensorplan {

/// Wander (ch. 3.2.2): "generate a heading randomly". Output: a unit heading in the task plane whose
/// angle is uniform on [0, 2 pi), drawn anew every period steps (and held in between, so the arm
/// wanders in straight stretches rather than jittering). Seeded: the same seed gives the same headings.
class Wander {
  public:
    /// @param period >= 1 control steps per heading. @throws std::invalid_argument for 0.
    Wander(std::uint64_t seed, int period);

    Eigen::Vector2d step();

  private:
    std::mt19937_64 rng_;
    int period_;
    int left_ = 0;
    Eigen::Vector2d heading_ = Eigen::Vector2d::UnitX();
};

}  // namespace sensorplan
