#pragma once
/// @file Between OMPL joint-space states and joint vectors.
#include <vector>

#include <ompl/base/StateSpace.h>
#include <Eigen/Core>

#include "sensorplan/kinematics/JointLimits.h"

namespace sensorplan {

/// @p angle in OMPL's SO2 range [-pi, pi) (libompl asserts it), where the library's own
/// convention (wrapAngle()) is (-pi, pi].
double omplAngle(double angle);

/// Reads and writes the joint values of states of a RealVectorStateSpace, an SO2StateSpace, or a
/// compound of them (nested compounds too), in component order. RealVector dimensions become
/// bounded joints (their bounds must be set); SO2 becomes a continuous joint over [-pi, pi).
class JointSpaceMapping {
  public:
    /// @throws ompl::Exception naming the offending subspace for any other kind of space.
    explicit JointSpaceMapping(const ompl::base::StateSpacePtr& space);

    int dof() const { return static_cast<int>(limits_.size()); }
    const std::vector<JointLimits>& limits() const { return limits_; }

    Eigen::VectorXd toVector(const ompl::base::State* state) const;
    void fromVector(const Eigen::VectorXd& q, ompl::base::State* state) const;

  private:
    struct Part {
        std::vector<unsigned> path;  // component indices from the root compound
        bool so2 = false;
        int dims = 1;
        int offset = 0;  // first joint of this part
    };
    void collect(const ompl::base::StateSpace* space, std::vector<unsigned>& path);
    static const ompl::base::State* descend(const ompl::base::State* s, const std::vector<unsigned>& path);
    static ompl::base::State* descend(ompl::base::State* s, const std::vector<unsigned>& path);

    std::vector<Part> parts_;
    std::vector<JointLimits> limits_;
};

}  // namespace sensorplan
