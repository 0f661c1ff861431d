#include "sensorplan/reactive/ReactiveOracle.h"

#include <cmath>
#include <memory>
#include <vector>

#include "SceneCheck.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/reactive/ToolMotion.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan {

namespace {
constexpr double kReachCheckSpacing = 0.002;  // m between the reach checks along an edge
// The probe that follows the tool's centre along an edge, and the spacing of its checks (no more
// than its diameter, so that no wall slips between two checks). Where the tool ball only grazes an
// obstacle between two free centres (a few mm deep on the scenes' cells), its centre stays farther
// than this from the obstacle.
constexpr double kProbeRadius = 0.01;
constexpr double kProbeSpacing = 0.01;
}  // namespace

ReactiveReachability reactiveReachability(const Scene& scene) {
    const Eigen::Vector4d start = checkReactiveScene(scene);
    const ToolMotion motion(*scene.scaraArm(), start);
    const TaskGrid& g = scene.taskGrid();
    ReactiveReachability r;
    r.free.assign(g.cellCount(), 0);
    r.reached.assign(g.cellCount(), 0);
    r.withinReach.assign(g.cellCount(), 0);
    for (std::size_t c = 0; c < g.cellCount(); ++c) {
        const std::optional<Eigen::Vector4d> q = motion.solve(g.center(c));
        r.withinReach[c] = q ? 1 : 0;
        r.free[c] = q && !scene.world().contact(Eigen::VectorXd(*q)) ? 1 : 0;
    }
    // The tool's centre must not cross an obstacle's surface on the way: mesh obstacles are surfaces
    // (a bucket's inside is free to FCL, but the tool cannot get there through the wall).
    const CollisionWorld& world = scene.world();
    const auto crosses = [&](const Eigen::Vector2d& p) {
        return world.sphereTouches(Eigen::Vector3d(p.x(), p.y(), motion.height()), kProbeRadius);
    };
    const auto joined = [&](std::size_t a, std::size_t b) {
        const Eigen::Vector2d pa = g.center(a), pb = g.center(b);
        const int n = static_cast<int>(std::ceil((pb - pa).norm() / kReachCheckSpacing));
        for (int k = 1; k < n; ++k)
            if (!motion.solve(pa + (pb - pa) * (double(k) / n))) return false;
        const int m = static_cast<int>(std::ceil((pb - pa).norm() / kProbeSpacing));
        for (int k = 0; k <= m; ++k)
            if (crosses(pa + (pb - pa) * (double(k) / m))) return false;
        return true;
    };
    const std::size_t first = *g.cellOf(motion.tool(start));
    if (!r.free[first]) return r;
    std::vector<std::size_t> queue{first}, next;
    r.reached[first] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        g.neighbors(queue[head], next);
        for (std::size_t n : next) {
            if (r.reached[n] || !r.free[n] || !joined(queue[head], n)) continue;
            r.reached[n] = 1;
            queue.push_back(n);
        }
    }
    r.cells = queue.size();
    return r;
}

}  // namespace sensorplan
