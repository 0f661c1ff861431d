#include "sensorplan/collision/CollisionWorld.h"

#include "Values.h"

#include "sensorplan/core/Angles.h"
#include "sensorplan/core/Error.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_result.h>

#include <cmath>
#include <stdexcept>

namespace sensorplan {

namespace {

using collision_detail::number;
using collision_detail::positive;
using collision_detail::vectorText;

/// Tight world AABB of a geometry's local AABB under tf (centre moved, half extents through |R|).
fcl::AABBd worldBox(const fcl::CollisionGeometryd& geometry, const Eigen::Isometry3d& tf) {
    const Eigen::Vector3d centre = 0.5 * (geometry.aabb_local.min_ + geometry.aabb_local.max_);
    const Eigen::Vector3d half = 0.5 * (geometry.aabb_local.max_ - geometry.aabb_local.min_);
    const Eigen::Vector3d c = tf * centre;
    const Eigen::Vector3d h = tf.linear().cwiseAbs() * half;
    return fcl::AABBd(c - h, c + h);
}

bool overlap(const fcl::AABBd& a, const fcl::AABBd& b) {
    return (a.min_.array() <= b.max_.array()).all() && (b.min_.array() <= a.max_.array()).all();
}

struct ShapePose {
    Eigen::Isometry3d tf;
    fcl::AABBd box;
};

}  // namespace

CollisionWorld::CollisionWorld(std::shared_ptr<MeshCache> cache) : cache_(std::move(cache)), request_(1, false) {
    if (!cache_) throw std::invalid_argument("CollisionWorld: no mesh cache");
}

CollisionWorld::CollisionWorld(CollisionWorld&& other) noexcept
    : cache_(std::move(other.cache_)),
      obstacles_(std::move(other.obstacles_)),
      arm_(std::move(other.arm_)),
      selfPairs_(std::move(other.selfPairs_)),
      selfCollision_(other.selfCollision_),
      request_(other.request_),
      stateChecks_(other.stateChecks_.load()),
      motionChecks_(other.motionChecks_.load()) {}

CollisionWorld& CollisionWorld::operator=(CollisionWorld&& other) noexcept {
    cache_ = std::move(other.cache_);
    obstacles_ = std::move(other.obstacles_);
    arm_ = std::move(other.arm_);
    selfPairs_ = std::move(other.selfPairs_);
    selfCollision_ = other.selfCollision_;
    request_ = other.request_;
    stateChecks_ = other.stateChecks_.load();
    motionChecks_ = other.motionChecks_.load();
    return *this;
}

// ---- obstacles

std::size_t CollisionWorld::addObstacleChecked(std::shared_ptr<fcl::CollisionGeometryd> geometry,
                                               const Eigen::Isometry3d& pose, std::string name) {
    if (!pose.matrix().allFinite()) throw InputError("obstacle \"" + name + "\": pose is not finite");
    geometry->computeLocalAABB();
    Obstacle obstacle;
    obstacle.object = std::make_unique<fcl::CollisionObjectd>(geometry, pose);
    obstacle.object->computeAABB();
    obstacle.box = worldBox(*geometry, pose);
    obstacle.name = std::move(name);
    obstacles_.push_back(std::move(obstacle));
    return obstacles_.size() - 1;
}

std::size_t CollisionWorld::addObstacle(std::shared_ptr<fcl::CollisionGeometryd> geometry,
                                        const Eigen::Isometry3d& pose, std::string name) {
    if (!geometry) throw std::invalid_argument("CollisionWorld::addObstacle: no geometry");
    if (name.empty()) name = "obstacle" + std::to_string(obstacles_.size());
    return addObstacleChecked(std::move(geometry), pose, std::move(name));
}

std::size_t CollisionWorld::addMesh(const std::string& path, const Eigen::Isometry3d& pose,
                                    const Eigen::Vector3d& scale, std::string name, MeshConvention convention) {
    if (name.empty()) name = "obstacle" + std::to_string(obstacles_.size());
    if (!pose.matrix().allFinite()) throw InputError("obstacle \"" + name + "\" (" + path + "): pose is not finite");
    return addObstacleChecked(cache_->bvh(path, scale, convention), pose, std::move(name));
}

Eigen::AlignedBox3d CollisionWorld::obstacleBounds(std::size_t i) const {
    const fcl::AABBd& box = obstacles_.at(i).box;
    return Eigen::AlignedBox3d(box.min_, box.max_);
}

std::size_t CollisionWorld::addBox(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose, std::string name) {
    if (name.empty()) name = "obstacle" + std::to_string(obstacles_.size());
    if (!positive(size.x()) || !positive(size.y()) || !positive(size.z()))
        throw InputError("obstacle \"" + name + "\": box size must be positive, got " + vectorText(size));
    return addObstacleChecked(std::make_shared<fcl::Boxd>(size), pose, std::move(name));
}

std::size_t CollisionWorld::addCylinder(double radius, double length, const Eigen::Isometry3d& pose, std::string name) {
    if (name.empty()) name = "obstacle" + std::to_string(obstacles_.size());
    if (!positive(radius))
        throw InputError("obstacle \"" + name + "\": cylinder radius must be positive, got " + number(radius));
    if (!positive(length))
        throw InputError("obstacle \"" + name + "\": cylinder length must be positive, got " + number(length));
    return addObstacleChecked(std::make_shared<fcl::Cylinderd>(radius, length), pose, std::move(name));
}

std::size_t CollisionWorld::addSphere(double radius, const Eigen::Isometry3d& pose, std::string name) {
    if (name.empty()) name = "obstacle" + std::to_string(obstacles_.size());
    if (!positive(radius))
        throw InputError("obstacle \"" + name + "\": sphere radius must be positive, got " + number(radius));
    return addObstacleChecked(std::make_shared<fcl::Sphered>(radius), pose, std::move(name));
}

// ---- the arm

void CollisionWorld::setArm(ArmCollisionModel arm) {
    selfPairs_.clear();
    const auto& shapes = arm.shapes();
    for (std::size_t a = 0; a < shapes.size(); ++a)
        for (std::size_t b = a + 1; b < shapes.size(); ++b)
            if (!arm.collisionAllowed(shapes[a].link, shapes[b].link)) selfPairs_.push_back({a, b});
    arm_ = std::move(arm);
}

const ArmCollisionModel& CollisionWorld::arm() const {
    if (!arm_) throw std::logic_error("CollisionWorld: no arm set");
    return *arm_;
}

// ---- checks

// @pre an arm is set and frames holds one frame per link.
std::optional<Contact> CollisionWorld::contactUncounted(const LinkFrames& frames) const {
    const auto& shapes = arm_->shapes();
    // Reused per thread, so that the shape poses are not allocated anew on every check.
    thread_local std::vector<ShapePose> poses;
    poses.resize(shapes.size());
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        poses[s].tf = frames[shapes[s].link] * shapes[s].offset;
        poses[s].box = worldBox(*shapes[s].geometry, poses[s].tf);
    }
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        for (const Obstacle& obstacle : obstacles_) {
            if (!overlap(poses[s].box, obstacle.box)) continue;
            fcl::CollisionResultd result;
            fcl::collide(shapes[s].geometry.get(), poses[s].tf, obstacle.object->collisionGeometry().get(),
                         obstacle.object->getTransform(), request_, result);
            if (result.isCollision()) return Contact{shapes[s].name, obstacle.name, false};
        }
    }
    if (selfCollision_) {
        for (const SelfPair& pair : selfPairs_) {
            if (!overlap(poses[pair.a].box, poses[pair.b].box)) continue;
            fcl::CollisionResultd result;
            fcl::collide(shapes[pair.a].geometry.get(), poses[pair.a].tf, shapes[pair.b].geometry.get(),
                         poses[pair.b].tf, request_, result);
            if (result.isCollision()) return Contact{shapes[pair.a].name, shapes[pair.b].name, true};
        }
    }
    return std::nullopt;
}

std::optional<Contact> CollisionWorld::contact(const LinkFrames& frames) const {
    const std::size_t links = arm().linkCount();
    if (frames.size() != links)
        throw std::invalid_argument("CollisionWorld: " + std::to_string(frames.size()) + " link frames for " +
                                    std::to_string(links) + " links");
    stateChecks_.fetch_add(1, std::memory_order_relaxed);
    return contactUncounted(frames);
}

void CollisionWorld::checkJoints(const Eigen::VectorXd& q, const char* what) const {
    const std::size_t dof = arm().dof();
    if (static_cast<std::size_t>(q.size()) != dof)
        throw std::invalid_argument(std::string("CollisionWorld: ") + what + " has " + std::to_string(q.size()) +
                                    " entries, the arm has " + std::to_string(dof) + " joints");
    if (!q.allFinite()) throw std::invalid_argument(std::string("CollisionWorld: ") + what + " is not finite");
}

std::optional<Contact> CollisionWorld::contact(const Eigen::VectorXd& q) const {
    checkJoints(q, "joint vector");
    const LinkFrames frames = arm_->linkFrames(q);
    stateChecks_.fetch_add(1, std::memory_order_relaxed);
    return contactUncounted(frames);
}

Eigen::VectorXd CollisionWorld::difference(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const {
    Eigen::VectorXd d = q1 - q0;
    const auto& wrap = arm_->wrap();
    for (Eigen::Index i = 0; i < d.size(); ++i)
        if (wrap[static_cast<std::size_t>(i)]) d[i] = wrapAngle(d[i]);
    return d;
}

std::size_t CollisionWorld::motionSteps(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double resolution) const {
    checkJoints(q0, "motion start");
    checkJoints(q1, "motion end");
    if (!positive(resolution))
        throw std::invalid_argument("CollisionWorld: motion resolution must be positive, got " + number(resolution));
    const double largest = difference(q0, q1).cwiseAbs().maxCoeff();
    if (largest == 0.0) return 1;
    // The one place that decides how many states a motion checks: never fewer than its length and
    // the resolution require (a resolution of 5e-324 made this inf, cast to size_t: one state).
    const double intervals = std::ceil(largest / resolution);
    if (!(intervals <= static_cast<double>(kMaxMotionStates - 1)))
        throw std::invalid_argument("CollisionWorld: a motion of " + number(largest) + " at resolution " +
                                    number(resolution) + " needs " + number(intervals + 1) +
                                    " checked states, more than " + std::to_string(kMaxMotionStates));
    const std::size_t states = static_cast<std::size_t>(intervals) + 1;
    if (static_cast<double>(states - 1) * resolution < largest * (1 - 1e-12))
        throw std::logic_error("CollisionWorld::motionSteps: " + std::to_string(states) + " states do not cover " +
                               number(largest) + " at resolution " + number(resolution));
    return states;
}

bool CollisionWorld::motionValid(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double resolution) const {
    const std::size_t states = motionSteps(q0, q1, resolution);
    motionChecks_.fetch_add(1, std::memory_order_relaxed);
    auto valid = [this](const Eigen::VectorXd& q) {
        const LinkFrames frames = arm_->linkFrames(q);
        stateChecks_.fetch_add(1, std::memory_order_relaxed);
        return !contactUncounted(frames);
    };
    if (!valid(q1)) return false;
    if (states == 1) return true;
    if (!valid(q0)) return false;
    const std::size_t n = states - 1;
    if (n == 1) return true;
    const Eigen::VectorXd d = difference(q0, q1);
    const auto& wrap = arm_->wrap();
    Eigen::VectorXd q(q0.size());
    // Bisection order without a queue: every 0 < k < n is s * odd for exactly one power of two s.
    std::size_t top = 1;
    while (top * 2 < n) top *= 2;
    for (std::size_t s = top; s >= 1; s /= 2) {
        for (std::size_t k = s; k < n; k += 2 * s) {
            q = q0 + (static_cast<double>(k) / static_cast<double>(n)) * d;
            for (Eigen::Index i = 0; i < q.size(); ++i)
                if (wrap[static_cast<std::size_t>(i)]) q[i] = wrapAngle(q[i]);
            if (!valid(q)) return false;
        }
    }
    return true;
}

CheckCounters CollisionWorld::counters() const {
    return CheckCounters{stateChecks_.load(std::memory_order_relaxed), motionChecks_.load(std::memory_order_relaxed)};
}

void CollisionWorld::resetCounters() {
    stateChecks_.store(0, std::memory_order_relaxed);
    motionChecks_.store(0, std::memory_order_relaxed);
}

}  // namespace sensorplan
