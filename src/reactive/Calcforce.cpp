#include "sensorplan/reactive/Calcforce.h"

#include <cmath>
#include <stdexcept>

#include "sensorplan/core/Text.h"

namespace sensorplan {

Calcforce::Calcforce(double threshold) : threshold_(threshold) {
    if (!std::isfinite(threshold) || threshold <= 0.0)
        throw std::invalid_argument("Calcforce: threshold " + formatNumber(threshold) + " N, must be > 0 and finite");
}

Force Calcforce::step(const Eigen::Vector3d& reading) const {
    Force f;
    f.vector = reading.head<2>();
    f.magnitude = f.vector.norm();
    if (f.magnitude > 0.0) f.direction = f.vector / f.magnitude;
    f.contact = f.magnitude > threshold_;
    return f;
}

}  // namespace sensorplan
