#pragma once
/// @file The oracle that judges reactive runs: which task cells the tool can really reach.
#include <cstdint>
#include <vector>

namespace sensorplan {

class Scene;

/// What a breadth-first search over the TRUE cell grid finds (an oracle for tests and reports; the
/// controller knows none of it). A cell is free when ToolMotion reaches its centre (quill, wrist and
/// elbow held as in the run) and the tool there touches nothing (CollisionWorld::contact, FCL's
/// boolean test); two 4-adjacent free cells are joined when, on the straight line between their
/// centres, the tool stays within reach (checked every 2 mm) and its centre crosses no obstacle's
/// surface (a 1 cm probe sphere, every 1 cm, touches nothing). An obstacle the tool ball only grazes
/// there does not cut the edge: the controller slides around it (Deciding). Mesh obstacles are
/// surfaces to FCL, so a cell inside a bucket can be "free"; the probe keeps it unreached, as the
/// tool cannot get in through the wall.
struct ReactiveReachability {
    std::vector<char> withinReach;  ///< per task cell: the tool can be put on its centre (obstacles aside)
    std::vector<char> free;         ///< per task cell
    std::vector<char> reached;      ///< per task cell: free and joined to the start cell
    std::uint64_t cells = 0;        ///< reached cells, start included
};

/// BFS from the cell under the tool at the scene's start. @throws as ReactiveController's constructor.
ReactiveReachability reactiveReachability(const Scene& scene);

}  // namespace sensorplan
