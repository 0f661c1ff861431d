#pragma once
/// @file The OMPL state of each graph vertex a sensor-based planner touched, made once and kept.
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <Eigen/Core>

#include "sensorplan/core/Types.h"

namespace sensorplan {

class JointLattice;
class JointSpaceMapping;

/// The anchors a lattice's vertex states keep off OMPL's wrap (offOmplWrap(), PathMerging.h):
/// @p lattice's lower limit (the start's value when anchored, else -pi) on a continuous joint whose
/// values, averaged with dyadic weights, can fall on the wrap (the anchor a whole or dyadic number
/// of steps from it), NaN on the others: their vertex states are not moved.
std::vector<double> so2Anchors(const JointLattice& lattice);

/// Vertex -> state, each made from the graph's configuration map on first use and freed with the
/// cache. The map is checked at every first use: a configuration of another length than the
/// space's joints, or with a value that is not finite, is an ompl::Exception naming the vertex
/// (nothing allocated for it), never a state of NaN. A joint j with a finite @p wrapAnchors[j]
/// (so2Anchors(): an SO2 joint of a lattice; NaN for the others, none on a user's graph or a car's
/// lattice) has its value wrapped into OMPL's [-pi, pi) and moved by offOmplWrap(value, anchor),
/// the anchor wrapped alike.
class VertexStates {
  public:
    using Configuration = std::function<Eigen::VectorXd(VertexId)>;
    /// @p mapping must outlive the cache; @p owner prefixes the messages (the planner's name).
    VertexStates(ompl::base::SpaceInformationPtr si, const JointSpaceMapping& mapping, Configuration configuration,
                 std::string owner, std::vector<double> wrapAnchors = {});
    ~VertexStates();
    VertexStates(const VertexStates&) = delete;
    VertexStates& operator=(const VertexStates&) = delete;

    /// The state of @p v. @throws ompl::Exception naming @p v for a configuration that is not one
    ompl::base::State* operator()(VertexId v);
    /// The state of @p v, made before. @throws std::out_of_range when it was not
    const ompl::base::State* at(VertexId v) const { return states_.at(v); }
    /// The configuration of @p v, checked as operator() checks it, off OMPL's wrap.
    Eigen::VectorXd configuration(VertexId v) const;
    /// Frees every state.
    void clear();

  private:
    ompl::base::SpaceInformationPtr si_;
    const JointSpaceMapping& mapping_;
    Configuration configuration_;
    std::string owner_;
    std::vector<double> wrapAnchors_;  // in OMPL's range, NaN for a joint left as it is
    std::unordered_map<VertexId, ompl::base::State*> states_;
};

}  // namespace sensorplan
