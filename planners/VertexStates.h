#pragma once
/// @file The OMPL state of each graph vertex a sensor-based planner touched, made once and kept.
#include <functional>
#include <string>
#include <unordered_map>

#include <ompl/base/SpaceInformation.h>
#include <Eigen/Core>

#include "sensorplan/core/Types.h"

namespace sensorplan {

class JointSpaceMapping;

/// Vertex -> state, each made from the graph's configuration map on first use and freed with the
/// cache. The map is checked at every first use: a configuration of another length than the
/// space's joints, or with a value that is not finite, is an ompl::Exception naming the vertex
/// (nothing allocated for it), never a state of NaN.
class VertexStates {
  public:
    using Configuration = std::function<Eigen::VectorXd(VertexId)>;
    /// @p mapping must outlive the cache; @p owner prefixes the messages (the planner's name).
    VertexStates(ompl::base::SpaceInformationPtr si, const JointSpaceMapping& mapping, Configuration configuration,
                 std::string owner);
    ~VertexStates();
    VertexStates(const VertexStates&) = delete;
    VertexStates& operator=(const VertexStates&) = delete;

    /// The state of @p v. @throws ompl::Exception naming @p v for a configuration that is not one
    ompl::base::State* operator()(VertexId v);
    /// The state of @p v, made before. @throws std::out_of_range when it was not
    const ompl::base::State* at(VertexId v) const { return states_.at(v); }
    /// The configuration of @p v, checked as operator() checks it.
    Eigen::VectorXd configuration(VertexId v) const;
    /// Frees every state.
    void clear();

  private:
    ompl::base::SpaceInformationPtr si_;
    const JointSpaceMapping& mapping_;
    Configuration configuration_;
    std::string owner_;
    std::unordered_map<VertexId, ompl::base::State*> states_;
};

}  // namespace sensorplan
