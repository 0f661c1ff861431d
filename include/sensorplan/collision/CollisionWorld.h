#pragma once
/// @file The simulated world an arm gropes in: FCL obstacles, the arm's link shapes, validity checks.
#include "sensorplan/collision/ArmCollisionModel.h"
#include "sensorplan/collision/MeshCache.h"

#include <fcl/geometry/collision_geometry.h>
#include <fcl/math/bv/AABB.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>
#include <Eigen/Geometry>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sensorplan {

/// The two things found touching: a link shape and an obstacle, or two link shapes (self-collision).
struct Contact {
    std::string first;   ///< link shape name
    std::string second;  ///< obstacle name, or the other link shape's name
    bool self = false;   ///< true for a link-link contact
};

/// How many checks were made since construction or the last resetCounters().
struct CheckCounters {
    std::uint64_t stateChecks = 0;   ///< arm configurations evaluated, by any function (also inside motions)
    std::uint64_t motionChecks = 0;  ///< motionFree() calls
};

/// Where a motion that is not free stopped: motionFree()'s optional report. The motion's states
/// are numbered k = 0..n from the q0 the caller gave.
struct MotionStop {
    std::size_t states = 0;            ///< n + 1, the states of the whole motion
    std::size_t firstContactStep = 0;  ///< k of the first state in contact, walking from q0
    double lastFreeFraction = 0.0;     ///< (k - 1) / n; 0 when q0 itself is in contact
    Eigen::VectorXd lastFree;          ///< state k - 1 of the motion (q0 when q0 is in contact)
    Contact contact;                   ///< what touches at state k
};

/// One motionFree() call as a MotionObserver sees it: the motion in its canonical direction (from
/// the lexicographically smaller configuration), every state checked, in the order checked, and
/// the verdict.
struct MotionRecord {
    Eigen::VectorXd from, to;
    std::vector<Eigen::VectorXd> states;
    bool free = true;
};
using MotionObserver = std::function<void(const MotionRecord&)>;

/// How near the arm is to touching at one configuration: CollisionWorld::proximity()'s answer.
struct Proximity {
    Contact pair;           ///< the contact contact(q) reports, or when free the nearest (shape, obstacle)
    std::size_t shape = 0;  ///< index into arm().shapes() of pair.first
    bool touching = false;  ///< pair is a contact
    /// m: the gap of the nearest pair when free (0 for shapes just touching, within FCL's tolerance,
    /// without a contact); when touching, minus the deepest penetration FCL
    /// reports for the pair (0 where FCL gives no depth, as for a mesh against a mesh).
    double distance = 0.0;
};

/// The deepest contact of one of the tool's shapes with one obstacle (CollisionWorld::toolContacts).
struct ToolContact {
    std::size_t obstacle = 0;                          ///< obstacle index
    double depth = 0.0;                                ///< penetration depth, m (>= 0)
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit, from the tool into the obstacle; zero if unknown
};

/// The "sensor" of the simulation (thesis ch. 2.3, 4.2): a trial motion fails when any part of the
/// arm touches an obstacle. Obstacles are FCL collision objects: meshes (one shared OBBRSS BVH per
/// file and scale, through a MeshCache) and primitives (box, cylinder, sphere). The arm is an
/// ArmCollisionModel; optional self-collision skips adjacent and allowed link pairs.
///
/// Broad phase: a plain loop. Each link shape's world AABB is compared with each obstacle's
/// precomputed world AABB and only overlapping pairs go to FCL's narrow phase. The scenes here hold
/// a handful of obstacles and links (tens of pairs), where this costs a few nanoseconds per pair,
/// less than keeping an FCL broad-phase manager updated on every query; and since nothing is
/// mutated, the checks are const and may run concurrently from several threads.
///
/// Mesh obstacles are surfaces: a link lying wholly inside a closed mesh, touching no triangle, is
/// not reported. Arms move there from outside, so a motion check at a resolution finer than the
/// link thickness meets the surface first.
///
/// Obstacles and the arm must be set up before checks start; adding them is not thread-safe.
class CollisionWorld {
  public:
    explicit CollisionWorld(std::shared_ptr<MeshCache> cache = MeshCache::global());
    CollisionWorld(CollisionWorld&& other) noexcept;
    CollisionWorld& operator=(CollisionWorld&& other) noexcept;
    CollisionWorld(const CollisionWorld&) = delete;
    CollisionWorld& operator=(const CollisionWorld&) = delete;

    // ---- obstacles. Each returns the obstacle's index; an empty name becomes "obstacle<index>".
    /// A mesh file read in @p convention, placed at pose, scaled along the file's axes first (see
    /// loadMesh()). @throw InputError as loadMesh does.
    std::size_t addMesh(const std::string& path, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
                        const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(), std::string name = "",
                        MeshConvention convention = MeshConvention::Ros);
    /// The world AABB of obstacle @p i (as the broad phase uses it).
    Eigen::AlignedBox3d obstacleBounds(std::size_t i) const;
    /// A box of edge lengths size (metres), centred at pose. @throw InputError for a size <= 0 or not finite.
    std::size_t addBox(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose, std::string name = "");
    /// A cylinder along pose's z axis, centred at pose. @throw InputError for a bad radius or length.
    std::size_t addCylinder(double radius, double length, const Eigen::Isometry3d& pose, std::string name = "");
    std::size_t addSphere(double radius, const Eigen::Isometry3d& pose, std::string name = "");
    /// Any FCL geometry (its local AABB is computed here).
    std::size_t addObstacle(std::shared_ptr<fcl::CollisionGeometryd> geometry, const Eigen::Isometry3d& pose,
                            std::string name = "");

    std::size_t obstacleCount() const { return obstacles_.size(); }
    const fcl::CollisionObjectd& obstacle(std::size_t i) const { return *obstacles_.at(i).object; }
    const std::string& obstacleName(std::size_t i) const { return obstacles_.at(i).name; }
    const std::shared_ptr<MeshCache>& meshCache() const { return cache_; }

    // ---- the arm
    void setArm(ArmCollisionModel arm);
    bool hasArm() const { return arm_.has_value(); }
    /// @throw std::logic_error when no arm is set.
    const ArmCollisionModel& arm() const;
    /// Lets link shape @p shape (an index into arm().shapes()) touch obstacle @p obstacle: MoveIt's
    /// allowed collision matrix between the arm and the world (a base standing on its table, a tool
    /// wiping a surface). No check reports that pair: contact(), stateValid(), motionFree() and
    /// everything calling them, toolContacts() and proximity(). setArm() forgets every allowed pair.
    /// @throw std::logic_error without an arm; std::out_of_range for a shape or obstacle not there.
    void allowContact(std::size_t shape, std::size_t obstacle);
    /// @return true when allowContact(shape, obstacle) was called (since the last setArm()).
    bool contactAllowed(std::size_t shape, std::size_t obstacle) const {
        const std::size_t i = obstacle * shapeCount_ + shape;
        return i < allowedContacts_.size() && allowedContacts_[i] != 0;
    }
    /// Also test link shapes against each other (non-adjacent, non-allowed pairs). Default off.
    void setSelfCollision(bool on) { selfCollision_ = on; }
    bool selfCollision() const { return selfCollision_; }

    // ---- checks (each evaluated configuration adds one to stateChecks)
    /// @return the first contact of the arm posed at frames, or nothing when it is free.
    /// @throw std::invalid_argument when frames.size() != arm().linkCount().
    std::optional<Contact> contact(const LinkFrames& frames) const;
    bool framesValid(const LinkFrames& frames) const { return !contact(frames); }
    /// @return the first contact at joint vector q. @throw std::invalid_argument for a wrong size or non-finite q.
    std::optional<Contact> contact(const Eigen::VectorXd& q) const;
    /// @return true when no link touches an obstacle (nor, with self-collision on, another link).
    bool stateValid(const Eigen::VectorXd& q) const { return !contact(q); }

    /// THE definition of a free motion: every sensor, validator and oracle of an arm asks this.
    /// The straight joint-space segment between q0 and q1 (on wrapping joints the shorter arc, the
    /// difference taken in (-pi, pi], as OMPL's SO2StateSpace interpolates) is checked at n + 1
    /// configurations a + (k/n)(b - a), k = 0..n, where n = ceil(max_i |q1_i - q0_i| / resolution)
    /// (motionSteps()): both endpoints and enough between them that no joint moves more than
    /// resolution (radians or metres) from one checked configuration to the next. q0 == q1 checks
    /// one configuration. The segment runs from a, the lexicographically smaller of q0 and q1, to b,
    /// so (q0, q1) and (q1, q0) check bit for bit the same configurations. The endpoints are used as
    /// given; interpolated angles of wrapping joints are brought into (-pi, pi].
    ///
    /// Without @p stop the order (b, a, then bisection) only makes failures cheap to find; the answer
    /// does not depend on it. With @p stop the states are checked in order from the caller's q0 and a
    /// motion that is not free says where it stopped (for OMPL's lastValid and for messages).
    /// @return false when any checked configuration has a contact.
    /// @throw std::invalid_argument for a wrong size, non-finite q, or resolution not > 0.
    bool motionFree(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double resolution,
                    MotionStop* stop = nullptr) const;
    /// @return n + 1 (or 1 when q0 == q1): the configurations motionFree(q0, q1, resolution) checks
    ///         when the motion is free. Does not count as a check.
    /// @throws std::invalid_argument for a resolution that is not positive, or a motion needing
    ///         more than kMaxMotionStates states
    std::size_t motionSteps(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double resolution) const;

    /// The most states one motion may check (10 M: a full turn at a resolution of 1e-6).
    static constexpr std::size_t kMaxMotionStates = 10'000'000;

    CheckCounters counters() const;
    void resetCounters();

    /// A diagnostic hook (tests): @p observer sees every motionFree() call from now on, or none
    /// when empty. Not to be changed while checks run; the observer must be thread-safe if checks
    /// run concurrently. Costs nothing when empty.
    void observeMotions(MotionObserver observer) const { observer_ = std::move(observer); }

    // ---- contact queries of the reactive layer (not validity checks: not counted)
    /// The contacts of the tool (the last link's shapes) at @p q: one per (tool shape, obstacle)
    /// pair in contact, with the deepest of up to @p contactsPerObstacle contacts FCL reports (depth
    /// and normal brought to one convention: positive depth, normal from the tool into the obstacle).
    /// @throw std::invalid_argument for a wrong size or non-finite q.
    std::vector<ToolContact> toolContacts(const Eigen::VectorXd& q, std::size_t contactsPerObstacle) const;
    /// The first contact at @p q, the one contact(q) reports, with its depth; when @p q is free, the
    /// link shape and obstacle nearest each other and their distance (allowed pairs left out). For
    /// diagnosis (scene check --goals): not counted as a check, and slower than one (FCL distances).
    /// @return none when @p q is free and there is no obstacle to be near.
    /// @throw std::invalid_argument for a wrong size or non-finite q.
    std::optional<Proximity> proximity(const Eigen::VectorXd& q) const;
    /// True when a sphere of @p radius at @p centre touches an obstacle.
    bool sphereTouches(const Eigen::Vector3d& centre, double radius) const;

  private:
    struct Obstacle {
        std::unique_ptr<fcl::CollisionObjectd> object;
        std::string name;
        fcl::AABBd box;  ///< world AABB
    };
    struct SelfPair {
        std::size_t a, b;  ///< shape indices
    };

    std::size_t addObstacleChecked(std::shared_ptr<fcl::CollisionGeometryd> geometry, const Eigen::Isometry3d& pose,
                                   std::string name);
    /// The first pair in contact at @p frames: shape a with obstacle b, or with shape b when self.
    struct Found {
        std::size_t a = 0, b = 0;
        bool self = false;
    };
    /// The first pair in contact, tested with @p request; @p result (when given) holds FCL's result for it.
    std::optional<Found> firstContact(const LinkFrames& frames, const fcl::CollisionRequestd& request,
                                      fcl::CollisionResultd* result) const;
    std::optional<Contact> contactUncounted(const LinkFrames& frames) const;
    Eigen::VectorXd difference(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const;
    void checkJoints(const Eigen::VectorXd& q, const char* what) const;

    std::shared_ptr<MeshCache> cache_;
    std::vector<Obstacle> obstacles_;
    std::optional<ArmCollisionModel> arm_;
    std::vector<SelfPair> selfPairs_;
    /// allowContact()'s pairs: entry obstacle * shapeCount_ + shape, as far as the last allowed obstacle.
    std::vector<char> allowedContacts_;
    std::size_t shapeCount_ = 0;
    bool selfCollision_ = false;
    fcl::CollisionRequestd request_;
    mutable std::atomic<std::uint64_t> stateChecks_{0};
    mutable std::atomic<std::uint64_t> motionChecks_{0};
    mutable MotionObserver observer_;
};

}  // namespace sensorplan
