#include "sensorplan/reactive/ForceSensor.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>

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
    struct ToolShape {
        std::size_t link;
        Eigen::Isometry3d offset;
        std::unique_ptr<fcl::CollisionObjectd> object;
    };
    std::vector<ToolShape> shapes;
    std::vector<Eigen::AlignedBox3d> obstacleBoxes;
    fcl::CollisionRequestd request{kContactsPerObstacle, true};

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
    for (const LinkShape& s : arm.shapes())
        if (s.link == tool)
            impl_->shapes.push_back({s.link, s.offset, std::make_unique<fcl::CollisionObjectd>(s.geometry)});
    if (impl_->shapes.empty()) throw std::invalid_argument("ForceSensor: the arm's last link (the tool) has no shape");
    for (std::size_t i = 0; i < world.obstacleCount(); ++i) impl_->obstacleBoxes.push_back(world.obstacleBounds(i));
}

ForceSensor::ForceSensor(ForceSensor&&) noexcept = default;
ForceSensor& ForceSensor::operator=(ForceSensor&&) noexcept = default;
ForceSensor::~ForceSensor() = default;

const ForceSensorOptions& ForceSensor::options() const {
    return impl_->options;
}

ForceReading ForceSensor::read(const Eigen::VectorXd& q) {
    Impl& m = *impl_;
    const LinkFrames frames = m.world.arm().linkFrames(q);
    ForceReading r;
    for (Impl::ToolShape& s : m.shapes) {
        s.object->setTransform(frames[s.link] * s.offset);
        s.object->computeAABB();
        const fcl::AABBd& a = s.object->getAABB();
        const Eigen::AlignedBox3d box(a.min_, a.max_);
        for (std::size_t i = 0; i < m.obstacleBoxes.size(); ++i) {
            if (!box.intersects(m.obstacleBoxes[i])) continue;
            fcl::CollisionResultd result;
            fcl::collide(s.object.get(), &m.world.obstacle(i), m.request, result);
            if (!result.isCollision()) continue;
            // FCL's own convention is a positive depth and a normal from the tool to the obstacle, but
            // for a shape against a mesh FCL 0.7 reports both negated (a negative depth, the normal
            // from the mesh to the shape): brought to the one convention here. The deepest contact
            // of the obstacle pushes the tool back along the normal.
            double depth = 0.0;
            Eigen::Vector3d normal = Eigen::Vector3d::Zero();
            for (std::size_t k = 0; k < result.numContacts(); ++k) {
                const fcl::Contactd& c = result.getContact(k);
                const double d = std::abs(c.penetration_depth);
                if (d > depth && c.normal.norm() > 0.0) {
                    depth = d;
                    normal = (c.penetration_depth < 0.0 ? -c.normal : c.normal).normalized();
                }
            }
            r.force -= m.options.stiffness * depth * normal;
            r.depth = std::max(r.depth, depth);
            ++r.touching;
        }
    }
    if (m.options.noise > 0.0)
        for (int k = 0; k < 3; ++k) r.force[k] += m.noise(m.rng);
    return r;
}

}  // namespace sensorplan
