#pragma once
/// @file Layer 1's Calcforce (thesis fig. 3-1): the force sensor's reading as a force in the task plane.
#include <Eigen/Core>

namespace sensorplan {

/// Calcforce's output: the force on the tool in the task plane (world x, y) and whether it means contact.
struct Force {
    Eigen::Vector2d vector = Eigen::Vector2d::Zero();     ///< N, on the tool (points away from what it touches)
    double magnitude = 0.0;                               ///< N, |vector|
    Eigen::Vector2d direction = Eigen::Vector2d::Zero();  ///< unit vector along vector; zero when magnitude is 0
    bool contact = false;                                 ///< magnitude > threshold (ch. 3.1, assumption 1)
};

/// Calcforce (ch. 3.2.1): "calculate the force from force sensor and get a force with magnitude and
/// direction", and check "whether the force is above a threshold, which implies the arm has contacted
/// an obstacle". The arm moves in the task plane only, so the vertical part of the reading is
/// dropped: a wrist sensor also feels the tool's weight and the floor, which do not steer it.
class Calcforce {
  public:
    /// @param threshold N, > 0 and finite. @throws std::invalid_argument otherwise.
    explicit Calcforce(double threshold);

    double threshold() const { return threshold_; }

    /// @param reading the sensor's force on the tool, N, world frame.
    Force step(const Eigen::Vector3d& reading) const;

  private:
    double threshold_;
};

}  // namespace sensorplan
