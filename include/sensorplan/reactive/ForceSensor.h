#pragma once
/// @file The simulated wrist force sensor of the ch. 3.4 lab (a JR3 between the wrist and the tool).
#include <cstdint>
#include <memory>

#include <Eigen/Core>

namespace sensorplan {

class CollisionWorld;

/// ForceSensor's model. Units as named; defaults are the reading of docs/REACTIVE.md.
struct ForceSensorOptions {
    double stiffness = 2000.0;  ///< N/m, > 0: the contact's spring, force = stiffness * penetration depth
    double noise = 0.05;        ///< N, >= 0: standard deviation of the Gaussian noise on each force component
    std::uint64_t seed = 1;     ///< the noise's seed
};

/// One reading.
struct ForceReading {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< N, on the tool, world frame, noise included
    double depth = 0.0;                               ///< m, the deepest penetration (noise-free), 0 when free
    int touching = 0;                                 ///< obstacles the tool touches
};

/// The force on the end-effector, from FCL contacts between the shapes of the arm's last link (the
/// tool: ch. 3.1, assumption 3, only the end-effector meets obstacles) and the world's obstacles.
/// Each touching obstacle pushes the tool along its deepest contact's normal (away from the
/// obstacle) with stiffness * depth, a linear spring; the forces of several obstacles add up. Gaussian
/// noise of the given deviation is added to every component of every reading (seeded), touching or not.
///
/// Mesh obstacles are surfaces (see CollisionWorld): the tool feels the wall it meets from outside,
/// which is how it meets it.
class ForceSensor {
  public:
    /// @param world with an arm set (CollisionWorld::setArm); kept by reference, must outlive this.
    /// @throws std::invalid_argument for a world without an arm, a last link without shapes, or a
    ///         stiffness not > 0 / noise < 0 (not finite).
    ForceSensor(const CollisionWorld& world, const ForceSensorOptions& options = {});
    ForceSensor(ForceSensor&&) noexcept;
    ForceSensor& operator=(ForceSensor&&) noexcept;
    ~ForceSensor();

    const ForceSensorOptions& options() const;

    /// The reading with the arm at joint vector @p q. @throws std::invalid_argument for a wrong size.
    ForceReading read(const Eigen::VectorXd& q);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sensorplan
