#pragma once
/// @file Helpers the collision sources share for validating and quoting user-given values.
#include <cmath>
#include <sstream>
#include <string>

namespace sensorplan::collision_detail {

/// True for a finite value above zero (sizes, radii, scales).
inline bool positive(double x) {
    return std::isfinite(x) && x > 0.0;
}

/// The value as a user would write it, for error messages.
inline std::string number(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

}  // namespace sensorplan::collision_detail
