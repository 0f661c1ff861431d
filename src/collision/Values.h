#pragma once
/// @file Helpers the collision sources share for validating and quoting user-given values.
#include <cmath>
#include <string>

#include <Eigen/Core>

#include "sensorplan/core/Text.h"

namespace sensorplan::collision_detail {

/// Significant digits of the values quoted in messages (std::ostream's default).
inline constexpr int kQuotedDigits = 6;

/// True for a finite value above zero (sizes, radii, scales).
inline bool positive(double x) {
    return std::isfinite(x) && x > 0.0;
}

/// The value as a user would write it, for error messages.
inline std::string number(double x) {
    return formatNumber(x, kQuotedDigits);
}

/// "(x, y, z)", for error messages.
inline std::string vectorText(const Eigen::Vector3d& v) {
    return "(" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ")";
}

}  // namespace sensorplan::collision_detail
