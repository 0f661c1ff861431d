#pragma once
/// @file The one angle convention of the library: angles and angle differences wrap into (-pi, pi].
///
/// A difference of exactly pi (a continuous joint of a 2-step lattice, or any motion half a turn
/// long) is +pi whichever way it is taken: jointDifference (the graph's edges), interpolateJoints
/// and the collision checker's motions all turn it the positive way round, so the motion an edge
/// stands for is the motion that is checked. OMPL's SO2 states live in [-pi, pi) instead; only the
/// code writing OMPL states converts (planners/JointSpaceMapping.cpp).

namespace sensorplan {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

/// Wraps an angle into (-pi, pi]. Exact (no rounding) for every finite angle.
double wrapAngle(double angle);

}  // namespace sensorplan
