#pragma once
/// @file Random grid worlds and problems of the thesis's ch. 7 experiments.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sensorplan/eval/Random.h"
#include "sensorplan/graph/GridGraph.h"

namespace sensorplan::eval {

/// The two obstacle kinds of ch. 7.4.3 (figs. 7-13, 7-14).
enum class ObstacleKind {
    CutEdges,         ///< small obstacles: each obstacle cuts exactly one edge (figs. 7-13, 7-15)
    BlockedClusters,  ///< big obstacles: each blocks a rectangle of cells, cutting every edge into it (7-14, 7-16)
    /// Big obstacles read the other way: each is a wall, a straight run of consecutive cut edges
    /// (fig. 7-16's sensitivity rows; the thesis's "each obstacle cuts several edges" allows both).
    CutWalls,
};

const char* toString(ObstacleKind kind);

/// How a random world is drawn. Every world starts as the full 4-connected grid (E = 2 w h - w - h
/// edges). A target fraction f of E is drawn uniformly from [0, maxClosedFraction] ("various
/// densities", ch. 7.3); obstacles are then added until at least round(f E) edges are closed:
///  - CutEdges: round(f E) distinct edges chosen uniformly are cut;
///  - BlockedClusters: rectangles with sides drawn uniformly from [minClusterSide, maxClusterSide]
///    cells, placed uniformly inside the grid (they may overlap), are blocked one after another
///    until the edges touching a blocked cell number at least round(f E);
///  - CutWalls: walls, each a straight run of [minWallLength, maxWallLength] (uniform) consecutive
///    parallel edges cut across one grid line, horizontal or vertical with equal chance, placed
///    uniformly inside the grid (they may overlap), are added until at least round(f E) edges are cut.
struct GridWorldSpec {
    int width = 20;   ///< cells, >= 2
    int height = 20;  ///< cells, >= 2
    ObstacleKind obstacles = ObstacleKind::CutEdges;
    double maxClosedFraction = 0.4;  ///< in [0, 1]
    int minClusterSide = 2;          ///< cells, >= 1
    int maxClusterSide = 4;          ///< cells, >= minClusterSide
    int minWallLength = 2;           ///< cut edges per wall, >= 1
    int maxWallLength = 4;           ///< cut edges per wall, >= minWallLength
};

struct GridWorld {
    GridGraph grid;
    double targetFraction = 0.0;      ///< f as drawn
    std::size_t obstacleCount = 0;    ///< cut edges, rectangles or walls placed
    std::size_t closedEdgeCount = 0;  ///< grid edges that are not passable
};

/// @throws std::invalid_argument naming the field for a spec outside the ranges above.
GridWorld randomGridWorld(const GridWorldSpec& spec, Rng& rng);

/// A find-goal problem whose goal is reachable (the thesis compares moves to reach a goal).
struct GridFindProblem {
    GridWorld world;
    VertexId start = kNoVertex;
    VertexId goal = kNoVertex;
    std::size_t rejectedDraws = 0;  ///< whole draws (world, start, goal) thrown away: goal unreachable
};

/// Draws a world, a start and a different goal uniformly among the free cells, and redraws all
/// three until the goal is reachable from the start.
/// @throws std::runtime_error after 100000 rejected draws.
GridFindProblem randomFindProblem(const GridWorldSpec& spec, Rng& rng);

/// A cover-goal problem: a world and a start drawn uniformly among its free cells. Nothing is
/// rejected: the robot covers whatever component it starts in.
struct GridCoverProblem {
    GridWorld world;
    VertexId start = kNoVertex;
};
GridCoverProblem randomCoverProblem(const GridWorldSpec& spec, Rng& rng);

/// The oracle: 1 for every cell reachable from @p start over passable edges (GridGraph::reachableFrom),
/// except that a blocked start, or one outside the grid, reaches nothing.
std::vector<char> reachableCells(const GridGraph& grid, VertexId start);

}  // namespace sensorplan::eval
