#include "sensorplan/planners/JointSpaceMapping.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/util/Exception.h>

namespace sensorplan {

namespace ob = ompl::base;

JointSpaceMapping::JointSpaceMapping(const ob::StateSpacePtr& space) {
    if (!space) throw ompl::Exception("JointSpaceMapping: no state space");
    std::vector<unsigned> path;
    collect(space.get(), path);
    if (limits_.empty())
        throw ompl::Exception("JointSpaceMapping: the state space '" + space->getName() + "' has no joints");
}

void JointSpaceMapping::collect(const ob::StateSpace* space, std::vector<unsigned>& path) {
    if (space->getType() == ob::STATE_SPACE_REAL_VECTOR) {
        const auto* rv = space->as<ob::RealVectorStateSpace>();
        const auto& b = rv->getBounds();
        Part p{path, false, static_cast<int>(rv->getDimension()), dof()};
        for (unsigned i = 0; i < rv->getDimension(); ++i) {
            if (!(b.low[i] < b.high[i]))
                throw ompl::Exception("JointSpaceMapping: subspace '" + space->getName() + "' dimension " +
                                      std::to_string(i) + " has bounds [" + std::to_string(b.low[i]) + ", " +
                                      std::to_string(b.high[i]) + "]; set bounds with low < high");
            limits_.push_back(JointLimits::bounded(b.low[i], b.high[i]));
        }
        parts_.push_back(p);
    } else if (space->getType() == ob::STATE_SPACE_SO2) {
        parts_.push_back(Part{path, true, 1, dof()});
        limits_.push_back(JointLimits::unlimited(-kPi));
    } else if (space->isCompound()) {
        const auto* c = space->as<ob::CompoundStateSpace>();
        for (unsigned i = 0; i < c->getSubspaceCount(); ++i) {
            path.push_back(i);
            collect(c->getSubspace(i).get(), path);
            path.pop_back();
        }
    } else {
        throw ompl::Exception("JointSpaceMapping: subspace '" + space->getName() +
                              "' is neither RealVector nor SO2 nor a compound of them; sensorplan's planners need a "
                              "joint space");
    }
}

const ob::State* JointSpaceMapping::descend(const ob::State* s, const std::vector<unsigned>& path) {
    for (unsigned i : path) s = s->as<ob::CompoundState>()->components[i];
    return s;
}

ob::State* JointSpaceMapping::descend(ob::State* s, const std::vector<unsigned>& path) {
    for (unsigned i : path) s = s->as<ob::CompoundState>()->components[i];
    return s;
}

Eigen::VectorXd JointSpaceMapping::toVector(const ob::State* state) const {
    Eigen::VectorXd q(dof());
    for (const Part& p : parts_) {
        const ob::State* s = descend(state, p.path);
        if (p.so2)
            q[p.offset] = s->as<ob::SO2StateSpace::StateType>()->value;
        else
            for (int i = 0; i < p.dims; ++i) q[p.offset + i] = s->as<ob::RealVectorStateSpace::StateType>()->values[i];
    }
    return q;
}

double omplAngle(double angle) {
    const double a = wrapAngle(angle);
    return a >= kPi ? a - kTwoPi : a;
}

void JointSpaceMapping::fromVector(const Eigen::VectorXd& q, ob::State* state) const {
    if (q.size() != dof())
        throw ompl::Exception("JointSpaceMapping: a joint vector of " + std::to_string(q.size()) +
                              " values for a space of " + std::to_string(dof()) + " joints");
    for (const Part& p : parts_) {
        ob::State* s = descend(state, p.path);
        if (p.so2) {
            s->as<ob::SO2StateSpace::StateType>()->value = omplAngle(q[p.offset]);
        } else
            for (int i = 0; i < p.dims; ++i) s->as<ob::RealVectorStateSpace::StateType>()->values[i] = q[p.offset + i];
    }
}

}  // namespace sensorplan
