#include "VertexStates.h"

#include <cmath>
#include <memory>

#include <ompl/util/Exception.h>

#include "sensorplan/core/Text.h"
#include "sensorplan/planners/JointSpaceMapping.h"

namespace sensorplan {

namespace ob = ompl::base;

VertexStates::VertexStates(ob::SpaceInformationPtr si, const JointSpaceMapping& mapping, Configuration configuration,
                           std::string owner)
    : si_(std::move(si)), mapping_(mapping), configuration_(std::move(configuration)), owner_(std::move(owner)) {}

VertexStates::~VertexStates() {
    clear();
}

Eigen::VectorXd VertexStates::configuration(VertexId v) const {
    Eigen::VectorXd q = configuration_(v);
    auto vertex = [&] { return owner_ + ": the graph's configuration of vertex " + std::to_string(v); };
    if (q.size() != mapping_.dof())
        throw ompl::Exception(vertex() + " has " + std::to_string(q.size()) + " values, the state space has " +
                              std::to_string(mapping_.dof()) + " joints");
    for (Eigen::Index j = 0; j < q.size(); ++j)
        if (!std::isfinite(q[j]))
            throw ompl::Exception(vertex() + " has joint " + std::to_string(j) + " = " + formatNumber(q[j]) +
                                  ", not a finite value");
    return q;
}

ob::State* VertexStates::operator()(VertexId v) {
    auto it = states_.find(v);
    if (it != states_.end()) return it->second;
    const Eigen::VectorXd q = configuration(v);  // throws before anything is allocated
    std::unique_ptr<ob::State, std::function<void(ob::State*)>> s(si_->allocState(),
                                                                  [this](ob::State* x) { si_->freeState(x); });
    mapping_.fromVector(q, s.get());
    auto slot = states_.emplace(v, nullptr).first;  // may throw: s still owns the state
    return slot->second = s.release();
}

void VertexStates::clear() {
    for (auto& kv : states_) si_->freeState(kv.second);
    states_.clear();
}

}  // namespace sensorplan
