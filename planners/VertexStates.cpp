#include "VertexStates.h"

#include <cmath>
#include <memory>

#include <ompl/util/Exception.h>

#include "sensorplan/core/Angles.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/planners/PathMerging.h"

namespace sensorplan {

namespace ob = ompl::base;

std::vector<double> so2Anchors(const JointLattice& lattice) {
    std::vector<double> anchors;
    for (std::size_t j = 0; j < lattice.limits().size(); ++j) {
        const JointLimits& l = lattice.limits()[j];
        // The wrap is x steps from the anchor. Averages of the joint's values with weights k / 2^20
        // (smoothBSpline's are halves of halves) fall on it only when x is a multiple of 2^-20;
        // an x of p / q, q odd, misses it at any depth (the horn's joints anchored at pi / 12 with 4
        // values: x = 11 / 6).
        const double units = (kPi - omplAngle(l.lo)) / (kTwoPi / lattice.steps()[j]) * 0x1p20;
        const bool reachesWrap = std::abs(units - std::round(units)) < 1e-4;
        anchors.push_back(l.continuous && reachesWrap ? l.lo : std::nan(""));
    }
    return anchors;
}

VertexStates::VertexStates(ob::SpaceInformationPtr si, const JointSpaceMapping& mapping, Configuration configuration,
                           std::string owner, std::vector<double> wrapAnchors)
    : si_(std::move(si)),
      mapping_(mapping),
      configuration_(std::move(configuration)),
      owner_(std::move(owner)),
      wrapAnchors_(std::move(wrapAnchors)) {
    for (double& a : wrapAnchors_)
        if (std::isfinite(a)) a = omplAngle(a);
}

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
    for (Eigen::Index j = 0; j < q.size() && static_cast<std::size_t>(j) < wrapAnchors_.size(); ++j) {
        const double anchor = wrapAnchors_[static_cast<std::size_t>(j)];
        if (std::isfinite(anchor)) q[j] = offOmplWrap(omplAngle(q[j]), anchor);
    }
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
