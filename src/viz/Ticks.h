#pragma once
// Private to sensorplan_viz: metre ticks along a picture's axes, the same in every picture.
#include <cmath>
#include <string>

#include "sensorplan/core/Text.h"

namespace sensorplan::viz {

/// A round tick spacing (1, 2 or 5 times a power of ten) giving about @p count ticks over @p span.
inline double tickStep(double span, int count) {
    const double raw = span / count;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * p >= raw) return m * p;
    return 10.0 * p;
}

/// Calls @p fn(v, label) for every multiple v of @p step in [lo, hi], labelled as a number (0, not -0).
template <class Fn>
void forEachTick(double lo, double hi, double step, Fn&& fn) {
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
        fn(v, formatNumber(std::abs(v) < step * 1e-9 ? 0.0 : v, 6));
}

}  // namespace sensorplan::viz
