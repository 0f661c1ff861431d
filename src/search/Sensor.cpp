#include "sensorplan/search/Sensor.h"

#include "sensorplan/graph/GridGraph.h"

namespace sensorplan {

bool GridSensor::tryMove(VertexId from, VertexId to) {
    return grid_.passable(from, to);
}

}  // namespace sensorplan
