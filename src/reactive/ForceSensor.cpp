#include "sensorplan/reactive/ForceSensor.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Text.h"

namespace sensorplan {

namespace {
// Contacts asked of FCL per obstacle: a sphere on a mesh touches a few triangles at once; the deepest
// of them gives the force, so a handful is plenty.
constexpr std::size_t kContactsPerObstacle = 8;
}  // namespace

struct ForceSensor::Impl {
    const CollisionWorld& world;
    ForceSensorOptions options;
    std::mt19937_64 rng;
    std::normal_distribution<double> noise;

    Impl(const CollisionWorld& w, const ForceSensorOptions& o)
        : world(w), options(o), rng(o.seed), noise(0.0, o.noise > 0.0 ? o.noise : 1.0) {}
};

ForceSensor::ForceSensor(const CollisionWorld& world, const ForceSensorOptions& options)
    : impl_(std::make_unique<Impl>(world, options)) {
    if (!std::isfinite(options.stiffness) || options.stiffness <= 0.0)
        throw std::invalid_argument("ForceSensor: stiffness " + formatNumber(options.stiffness) +
                                    " N/m, must be > 0 and finite");
    if (!std::isfinite(options.noise) || options.noise < 0.0)
        throw std::invalid_argument("ForceSensor: noise " + formatNumber(options.noise) +
                                    " N, must be >= 0 and finite");
    if (!world.hasArm()) throw std::invalid_argument("ForceSensor: the world has no arm");
    const ArmCollisionModel& arm = world.arm();
    const std::size_t tool = arm.linkCount() - 1;
    bool toolShaped = false;
    for (const LinkShape& s : arm.shapes()) toolShaped |= s.link == tool;
    if (!toolShaped) throw std::invalid_argument("ForceSensor: the arm's last link (the tool) has no shape");
}

ForceSensor::ForceSensor(ForceSensor&&) noexcept = default;
ForceSensor& ForceSensor::operator=(ForceSensor&&) noexcept = default;
ForceSensor::~ForceSensor() = default;

const ForceSensorOptions& ForceSensor::options() const {
    return impl_->options;
}

ForceReading ForceSensor::read(const Eigen::VectorXd& q) {
    Impl& m = *impl_;
    ForceReading r;
    // The deepest contact of each (tool shape, obstacle) pair pushes the tool back along its normal.
    for (const ToolContact& c : m.world.toolContacts(q, kContactsPerObstacle)) {
        r.force -= m.options.stiffness * c.depth * c.normal;
        r.depth = std::max(r.depth, c.depth);
        ++r.touching;
    }
    if (m.options.noise > 0.0)
        for (int k = 0; k < 3; ++k) r.force[k] += m.noise(m.rng);
    return r;
}

}  // namespace sensorplan
