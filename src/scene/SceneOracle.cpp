#include "sensorplan/scene/SceneOracle.h"

#include <deque>

#include "sensorplan/scene/ArmSensor.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan {

Reachability reachability(const Scene& scene) {
    const Graph& graph = scene.graph();
    ArmSensor truth(scene);  // the same motion checks the agents' sensor makes
    std::vector<char> seen(static_cast<std::size_t>(graph.idBound()), 0);
    Reachability out;
    out.cellReached.assign(scene.taskGrid().cellCount(), false);
    auto reach = [&](VertexId v) {
        seen[static_cast<std::size_t>(v)] = 1;
        ++out.vertices;
        if (const std::optional<std::size_t> c = scene.cell(v); c && !out.cellReached[*c]) {
            out.cellReached[*c] = true;
            ++out.cells;
        }
    };
    std::deque<VertexId> queue{scene.startVertex()};
    reach(scene.startVertex());
    std::vector<VertexId> nbrs;
    while (!queue.empty()) {
        const VertexId u = queue.front();
        queue.pop_front();
        graph.neighbors(u, nbrs);
        for (VertexId v : nbrs) {
            if (seen[static_cast<std::size_t>(v)] || !truth.tryMove(u, v)) continue;
            reach(v);
            queue.push_back(v);
        }
    }
    out.motionChecks = truth.motionChecks();
    return out;
}

std::uint64_t reachableCells(const Scene& scene) {
    return reachability(scene).cells;
}

}  // namespace sensorplan
