#include "ProblemText.h"

#include "sensorplan/core/Angles.h"

namespace sensorplan::eval::detail {

const char* const kMoveDefinition =
    "moves = successful traversals, back-steps included; failed attempts (trial motions into an obstacle) not "
    "counted";
const char* const kAttemptDefinition = "moves + failed attempts: every trial motion counts";

std::string gridText(int side) {
    return std::to_string(side) + "x" + std::to_string(side);
}

std::string worldText(const GridWorldSpec& spec, const std::string& size) {
    std::string s = (size.empty() ? gridText(spec.width) : size) + " 4-connected grid; a fraction f ~ U[0, " +
                    formatFixed(spec.maxClosedFraction, 2) + "] of its edges closed by ";
    if (spec.obstacles == ObstacleKind::CutEdges)
        s += "small obstacles that each cut one edge (f E distinct random edges cut)";
    else if (spec.obstacles == ObstacleKind::CutWalls)
        s += "big obstacles read as walls: straight runs of " + std::to_string(spec.minWallLength) + ".." +
             std::to_string(spec.maxWallLength) + " consecutive cut edges, added until f E edges are cut";
    else
        s += "big obstacles: random " + std::to_string(spec.minClusterSide) + ".." +
             std::to_string(spec.maxClusterSide) +
             "-cell rectangles of blocked cells (each cuts every edge into it), added until f E edges are closed";
    return s;
}

std::string findText(const GridWorldSpec& spec, const std::string& size) {
    return worldText(spec, size) +
           "; start and goal uniform among free cells; world, start and goal redrawn until the goal is reachable "
           "(unreachable problems excluded)";
}

std::string coverText(const GridWorldSpec& spec) {
    return worldText(spec) +
           "; cover-goal: every cell but the start is a goal (ch. 7.4.5); start uniform among free cells; every "
           "problem kept (the robot covers the component it starts in)";
}

std::string armText(const ArmWorldSpec& s, const SheetGraph& g) {
    return "planar 2-link arm, links " + formatFixed(s.link1, 0) + " and " + formatFixed(s.link2, 0) +
           ", both joints in [-" + formatFixed(s.jointLimit / kPi * 3, 0) + "pi/3, " +
           formatFixed(s.jointLimit / kPi * 3, 0) + "pi/3], base at the centre of a " + gridText(s.gridSide) +
           " task grid of " + formatFixed(s.cellSize, 1) +
           " m cells; joint graph = SheetGraph (elbow-up and elbow-down sheets, " + std::to_string(g.idBound()) +
           " vertices, " + std::to_string(g.edgeCount()) + " edges incl. " + std::to_string(g.crossEdgeCount()) +
           " cross edges). Obstacles: random discs in the task plane (radius " + formatFixed(s.minRadius, 1) + ".." +
           formatFixed(s.maxRadius, 1) + " m, centre uniform over the grid, at least " +
           formatFixed(s.baseClearance, 1) + " m clear of the base), added until a fraction f ~ U[0, " +
           formatFixed(s.maxClosedFraction, 2) +
           "] of the joint graph's edges is closed (as the grid worlds); the sensor closes a joint-space edge when a "
           "link segment touches a disc anywhere "
           "along the straight joint motion (sampled every " +
           formatFixed(s.motionStep, 2) + " rad)";
}

}  // namespace sensorplan::eval::detail
