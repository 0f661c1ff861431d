#pragma once
/// @file The robot's only contact with the world: try a motion, learn whether it succeeded.
#include "sensorplan/core/Types.h"

namespace sensorplan {

class GridGraph;

/// A trial motion (thesis ch. 2.3, 5.2): the robot tries to move along the edge u -> v. On
/// success it is at v; on failure (a contact, a force above threshold) it stays at u and the
/// edge is closed. For arms this is an FCL motion check; for grids a look-up in the true map.
class Sensor {
  public:
    virtual ~Sensor() = default;
    /// @return true when the motion u -> v succeeds.
    virtual bool tryMove(VertexId from, VertexId to) = 0;
};

/// Senses a GridGraph's blocked cells and cut edges.
class GridSensor : public Sensor {
  public:
    explicit GridSensor(const GridGraph& grid) : grid_(grid) {}
    bool tryMove(VertexId from, VertexId to) override;

  private:
    const GridGraph& grid_;
};

}  // namespace sensorplan
