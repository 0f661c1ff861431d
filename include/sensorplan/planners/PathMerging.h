#pragma once
/// @file Straight runs of a path merged into one segment each, where that is exact: the path a
/// user hands on (to og::PathSimplifier, a controller) has states only at turns.
#include <cstdint>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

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

}  // namespace sensorplan
