#include "sensorplan/core/Angles.h"

#include <cmath>

namespace sensorplan {

double wrapAngle(double angle) {
    double r = std::remainder(angle, kTwoPi);  // in [-pi, pi], exactly angle - n 2 pi
    if (r <= -kPi) r += kTwoPi;
    return r;
}

}  // namespace sensorplan
