#include "sensorplan/cspace/ConfigurationGraph.h"

#include <stdexcept>
#include <string>

namespace sensorplan {

std::optional<TaskGroups> ConfigurationGraph::taskGroups(const TaskMap& map, std::size_t cellCount,
                                                         const std::function<bool()>& shouldStop) const {
    if (!vertexCount())
        throw std::logic_error("taskGroups: " + std::to_string(idBound()) + " vertices are too many to enumerate");
    TaskGroups groups(cellCount, idBound());
    for (VertexId v = 0; v < idBound(); ++v) {
        if (v % 4096 == 0 && shouldStop && shouldStop()) return std::nullopt;
        if (!isVertex(v)) continue;
        const std::optional<std::size_t> c = map(configuration(v));
        if (c && *c < cellCount) groups.add(v, *c);
    }
    return groups;
}

}  // namespace sensorplan
