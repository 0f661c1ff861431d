#pragma once
/// @file Straight runs of a path merged into one segment each, where that is exact: the path a
/// user hands on (to og::PathSimplifier, a controller) has states only at turns.
#include <cstdint>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "sensorplan/core/Types.h"
#include "sensorplan/planners/JointSpaceMapping.h"

namespace sensorplan {

/// True when @p space interpolates its joint values componentwise and linearly, so that a motion
/// along a constant direction in joint coordinates is one segment: exactly RealVectorStateSpace,
/// SO2StateSpace (the short way round), SE2StateSpace or a plain CompoundStateSpace of these.
/// Dubins, Reeds-Shepp and any subclass that may interpolate otherwise are false.
bool straightInterpolation(const ompl::base::StateSpace* space);

/// @p path with every run of consecutive segments along one direction in joint coordinates (the
/// same sense; the short way round on SO2 joints, the run's whole turn under pi) replaced by one
/// segment from its first to its last state. Interpolating a merged segment visits exactly the
/// states of the run it replaces (at the run's fractions of its length in joint coordinates) and,
/// between them, the run's own motions. Each merged segment is checked anyway: the space's
/// interpolate() must meet every state it replaces (within 1e-9 of the run's length) and
/// si->checkMotion() must pass (its samples differ from those of the run's motions); one that fails
/// is split in halves until its parts pass (at worst the run's own segments). A copy of @p path
/// when straightInterpolation() is false for the space. @p motionChecks, if given, is increased by
/// the si->checkMotion() calls made.
ompl::geometric::PathGeometricPtr mergeStraightRuns(const ompl::base::SpaceInformationPtr& si,
                                                    const JointSpaceMapping& mapping,
                                                    const ompl::geometric::PathGeometric& path,
                                                    std::uint64_t* motionChecks = nullptr);

/// How far offOmplWrap() moves an SO2 value at most (radians).
constexpr double kWrapNudge = 1e-10;

/// @p value (an SO2 joint's value in OMPL's range [-pi, pi)) moved by at most kWrapNudge so that values either side of
/// the wrap are never symmetric about it, @p anchor (also in [-pi, pi)) and -pi kept exactly: the value's offset grows
/// linearly from 0 at the anchor to kWrapNudge at the wrap, on the longer side of the anchor (up to it from -pi, or
/// down to it from pi), monotonic and within [-pi, pi). (-pi is symmetric only to itself, and a checker's degenerate
/// case is often there: the horn's link folded back onto the one before touches it exactly.) Why: OMPL 1.5's
/// SO2StateSpace::interpolate() returns exactly +pi, outside the bounds its satisfiesBounds() and distance() assert,
/// for the midpoint of a turn up across the wrap from a to -a (a > pi / 2), and PathSimplifier::smoothBSpline() makes
/// such midpoints (subdivide()) and checks motions to them (SO2StateSpace::distance's assertion ends the process). A
/// uniform SO2 lattice anchored at 0 or -pi has such pairs beside the wrap (±(pi - pi / n) for n values, n odd; ±(pi -
/// 2 pi / n) around -pi, n even), and a lattice path that turns across it has them in consecutive states. With the jump
/// at the wrap (every offset of one sign) two values either side of it, and the averages smoothBSpline makes of them,
/// sum to a multiple of the lattice's spacing plus the offsets of the states past the wrap in them: a state on a
/// segment across the wrap, past it, is at least half the far end, so that sum is off 0 by half the nudge or more, far
/// above the rounding (1e-16). Within [-pi, pi) the nudge is linear on either side of the anchor, so straight runs of a
/// lattice stay straight to 3e-11 of their direction (mergeStraightRuns' tolerance: 1e-9); a run across the wrap may be
/// split there when a joint's spacing is under 0.1 rad.
double offOmplWrap(double value, double anchor);

}  // namespace sensorplan
