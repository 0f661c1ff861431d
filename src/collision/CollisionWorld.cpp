#include "sensorplan/collision/CollisionWorld.h"

#include "Values.h"

#include "sensorplan/core/Angles.h"
#include "sensorplan/core/Error.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_result.h>
#include <fcl/narrowphase/distance.h>
#include <fcl/narrowphase/distance_request.h>
#include <fcl/narrowphase/distance_result.h>

#include <algorithm>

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
      allowedContacts_(std::move(other.allowedContacts_)),
      shapeCount_(other.shapeCount_),
      selfCollision_(other.selfCollision_),
      request_(other.request_),
      stateChecks_(other.stateChecks_.load()),
      motionChecks_(other.motionChecks_.load()),
      observer_(std::move(other.observer_)) {}

CollisionWorld& CollisionWorld::operator=(CollisionWorld&& other) noexcept {
    cache_ = std::move(other.cache_);
    obstacles_ = std::move(other.obstacles_);
    arm_ = std::move(other.arm_);
    selfPairs_ = std::move(other.selfPairs_);
    allowedContacts_ = std::move(other.allowedContacts_);
    shapeCount_ = other.shapeCount_;
    selfCollision_ = other.selfCollision_;
    request_ = other.request_;
    stateChecks_ = other.stateChecks_.load();
    motionChecks_ = other.motionChecks_.load();
    observer_ = std::move(other.observer_);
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
    allowedContacts_.clear();
    shapeCount_ = shapes.size();
    arm_ = std::move(arm);
}

void CollisionWorld::allowContact(std::size_t shape, std::size_t obstacle) {
    if (!arm_) throw std::logic_error("CollisionWorld::allowContact: no arm set");
    if (shape >= shapeCount_)
        throw std::out_of_range("CollisionWorld::allowContact: shape " + std::to_string(shape) + " of " +
                                std::to_string(shapeCount_));
    if (obstacle >= obstacles_.size())
        throw std::out_of_range("CollisionWorld::allowContact: obstacle " + std::to_string(obstacle) + " of " +
                                std::to_string(obstacles_.size()));
    const std::size_t i = obstacle * shapeCount_ + shape;
    if (allowedContacts_.size() <= i) allowedContacts_.resize((obstacle + 1) * shapeCount_, 0);
    allowedContacts_[i] = 1;
}

const ArmCollisionModel& CollisionWorld::arm() const {
    if (!arm_) throw std::logic_error("CollisionWorld: no arm set");
    return *arm_;
}

// ---- checks

// @pre an arm is set and frames holds one frame per link.
std::optional<CollisionWorld::Found> CollisionWorld::firstContact(const LinkFrames& frames,
                                                                  const fcl::CollisionRequestd& request,
                                                                  fcl::CollisionResultd* out) const {
    const auto& shapes = arm_->shapes();
    // Reused per thread, so that the shape poses are not allocated anew on every check.
    thread_local std::vector<ShapePose> poses;
    poses.resize(shapes.size());
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        poses[s].tf = frames[shapes[s].link] * shapes[s].offset;
        poses[s].box = worldBox(*shapes[s].geometry, poses[s].tf);
    }
    fcl::CollisionResultd scratch;
    fcl::CollisionResultd& result = out ? *out : scratch;
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        for (std::size_t o = 0; o < obstacles_.size(); ++o) {
            const Obstacle& obstacle = obstacles_[o];
            if (!overlap(poses[s].box, obstacle.box) || contactAllowed(s, o)) continue;
            result.clear();
            fcl::collide(shapes[s].geometry.get(), poses[s].tf, obstacle.object->collisionGeometry().get(),
                         obstacle.object->getTransform(), request, result);
            if (result.isCollision()) return Found{s, o, false};
        }
    }
    if (selfCollision_) {
        for (const SelfPair& pair : selfPairs_) {
            if (!overlap(poses[pair.a].box, poses[pair.b].box)) continue;
            result.clear();
            fcl::collide(shapes[pair.a].geometry.get(), poses[pair.a].tf, shapes[pair.b].geometry.get(),
                         poses[pair.b].tf, request, result);
            if (result.isCollision()) return Found{pair.a, pair.b, true};
        }
    }
    return std::nullopt;
}

std::optional<Contact> CollisionWorld::contactUncounted(const LinkFrames& frames) const {
    const std::optional<Found> f = firstContact(frames, request_, nullptr);
    if (!f) return std::nullopt;
    const auto& shapes = arm_->shapes();
    return Contact{shapes[f->a].name, f->self ? shapes[f->b].name : obstacles_[f->b].name, f->self};
}

std::optional<Proximity> CollisionWorld::proximity(const Eigen::VectorXd& q) const {
    checkJoints(q, "joint vector");
    const LinkFrames frames = arm_->linkFrames(q);
    const auto& shapes = arm_->shapes();
    const fcl::CollisionRequestd request(16, true);
    fcl::CollisionResultd result;
    if (const std::optional<Found> f = firstContact(frames, request, &result)) {
        Proximity p;
        p.pair = Contact{shapes[f->a].name, f->self ? shapes[f->b].name : obstacles_[f->b].name, f->self};
        p.shape = f->a;
        p.touching = true;
        double depth = 0.0;
        for (std::size_t k = 0; k < result.numContacts(); ++k)
            depth = std::max(depth, std::abs(result.getContact(k).penetration_depth));
        p.distance = -depth;
        return p;
    }
    std::optional<Proximity> nearest;
    const fcl::DistanceRequestd request2;
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        const Eigen::Isometry3d tf = frames[shapes[s].link] * shapes[s].offset;
        for (std::size_t o = 0; o < obstacles_.size(); ++o) {
            if (contactAllowed(s, o)) continue;
            fcl::DistanceResultd d;
            fcl::distance(shapes[s].geometry.get(), tf, obstacles_[o].object->collisionGeometry().get(),
                          obstacles_[o].object->getTransform(), request2, d);
            // FCL says -1 for shapes that overlap within its tolerance (touching, no contact here): 0.
            const double gap = std::max(0.0, d.min_distance);
            if (nearest && !(gap < nearest->distance)) continue;
            nearest = Proximity{Contact{shapes[s].name, obstacles_[o].name, false}, s, false, gap};
        }
    }
    return nearest;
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

namespace {

/// q1 < q0 in lexicographic order (the first differing joint decides).
bool lexicographicallyLess(const Eigen::VectorXd& q1, const Eigen::VectorXd& q0) {
    for (Eigen::Index i = 0; i < q0.size(); ++i)
        if (q1[i] != q0[i]) return q1[i] < q0[i];
    return false;
}

}  // namespace

bool CollisionWorld::motionFree(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double resolution,
                                MotionStop* stop) const {
    const std::size_t states = motionSteps(q0, q1, resolution);
    motionChecks_.fetch_add(1, std::memory_order_relaxed);
    // The canonical direction a -> b: the same configurations whichever way the caller asks.
    const bool reversed = lexicographicallyLess(q1, q0);
    const Eigen::VectorXd& a = reversed ? q1 : q0;
    const Eigen::VectorXd& b = reversed ? q0 : q1;
    const std::size_t n = states - 1;
    const Eigen::VectorXd d = n > 1 ? difference(a, b) : Eigen::VectorXd();
    const auto& wrap = arm_->wrap();
    Eigen::VectorXd q(a.size());
    // State j of the canonical segment (j = 0..n).
    auto state = [&](std::size_t j) -> const Eigen::VectorXd& {
        if (j == 0) return a;
        if (j == n) return b;
        q = a + (static_cast<double>(j) / static_cast<double>(n)) * d;
        for (Eigen::Index i = 0; i < q.size(); ++i)
            if (wrap[static_cast<std::size_t>(i)]) q[i] = wrapAngle(q[i]);
        return q;
    };
    MotionRecord* record = nullptr;
    MotionRecord observed;
    if (observer_) {
        observed.from = a;
        observed.to = b;
        record = &observed;
    }
    // The order of the checks: with a stop report from the caller's q0 on; else b, a, then bisection
    // (every 0 < k < n is s * odd for exactly one power of two s).
    std::size_t top = 1;
    while (top * 2 < n) top *= 2;
    std::size_t s = top, k = top;  // the bisection's position
    auto nextIndex = [&](std::size_t i) {
        if (stop != nullptr) return reversed ? n - i : i;
        if (i == 0) return n;
        if (i == 1) return std::size_t{0};
        const std::size_t j = k;
        k += 2 * s;
        if (k >= n) {
            s /= 2;
            k = s;
        }
        return j;
    };
    bool free = true;
    for (std::size_t i = 0; i < states && free; ++i) {
        const std::size_t j = nextIndex(i);
        const Eigen::VectorXd& x = state(j);
        if (record) record->states.push_back(x);
        const LinkFrames frames = arm_->linkFrames(x);
        stateChecks_.fetch_add(1, std::memory_order_relaxed);
        const std::optional<Contact> c = contactUncounted(frames);  // FCL
        if (!c) continue;
        free = false;
        if (stop != nullptr) {
            stop->states = states;
            stop->firstContactStep = i;
            const std::size_t last = i == 0 ? 0 : i - 1;
            stop->lastFreeFraction = n == 0 ? 0.0 : static_cast<double>(last) / static_cast<double>(n);
            stop->lastFree = state(reversed ? n - last : last);
            stop->contact = *c;
        }
    }
    if (record) {
        record->free = free;
        observer_(*record);
    }
    return free;
}

std::vector<ToolContact> CollisionWorld::toolContacts(const Eigen::VectorXd& q, std::size_t contactsPerObstacle) const {
    checkJoints(q, "joint vector");
    const LinkFrames frames = arm_->linkFrames(q);
    const std::size_t tool = arm_->linkCount() - 1;
    const fcl::CollisionRequestd request(contactsPerObstacle, true);
    std::vector<ToolContact> out;
    const std::vector<LinkShape>& shapes = arm_->shapes();
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        const LinkShape& shape = shapes[s];
        if (shape.link != tool) continue;
        const Eigen::Isometry3d tf = frames[shape.link] * shape.offset;
        const fcl::AABBd box = worldBox(*shape.geometry, tf);
        for (std::size_t i = 0; i < obstacles_.size(); ++i) {
            const Obstacle& obstacle = obstacles_[i];
            if (!overlap(box, obstacle.box) || contactAllowed(s, i)) continue;
            fcl::CollisionResultd result;
            fcl::collide(shape.geometry.get(), tf, obstacle.object->collisionGeometry().get(),
                         obstacle.object->getTransform(), request, result);
            if (!result.isCollision()) continue;
            // FCL's own convention is a positive depth and a normal from the tool to the obstacle, but
            // for a shape against a mesh FCL 0.7 reports both negated (a negative depth, the normal
            // from the mesh to the shape): brought to the one convention here, the deepest kept.
            ToolContact touch;
            touch.obstacle = i;
            for (std::size_t k = 0; k < result.numContacts(); ++k) {
                const fcl::Contactd& c = result.getContact(k);
                const double depth = std::abs(c.penetration_depth);
                if (depth > touch.depth && c.normal.norm() > 0.0) {
                    touch.depth = depth;
                    touch.normal = (c.penetration_depth < 0.0 ? -c.normal : c.normal).normalized();
                }
            }
            out.push_back(touch);
        }
    }
    return out;
}

bool CollisionWorld::sphereTouches(const Eigen::Vector3d& centre, double radius) const {
    const auto sphere = std::make_shared<fcl::Sphered>(radius);
    const fcl::AABBd box(centre.array() - radius, centre.array() + radius);
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.translation() = centre;
    for (const Obstacle& obstacle : obstacles_) {
        if (!overlap(box, obstacle.box)) continue;
        const fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        if (fcl::collide(sphere.get(), tf, obstacle.object->collisionGeometry().get(), obstacle.object->getTransform(),
                         request, result) > 0)
            return true;
    }
    return false;
}

CheckCounters CollisionWorld::counters() const {
    return CheckCounters{stateChecks_.load(std::memory_order_relaxed), motionChecks_.load(std::memory_order_relaxed)};
}

void CollisionWorld::resetCounters() {
    stateChecks_.store(0, std::memory_order_relaxed);
    motionChecks_.store(0, std::memory_order_relaxed);
}

}  // namespace sensorplan
