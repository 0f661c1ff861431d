#include "sensorplan/reactive/Halt.h"

#include <stdexcept>
#include <string>

namespace sensorplan {

Halt::Halt(int retreatSteps) : retreatSteps_(retreatSteps) {
    if (retreatSteps < 1)
        throw std::invalid_argument("Halt: retreatSteps " + std::to_string(retreatSteps) + ", must be >= 1");
}

HaltOutput Halt::step(const Force& force) {
    HaltOutput out;
    const bool onset = force.contact && !touching_;
    touching_ = force.contact;
    if (onset && remaining_ == 0) {
        ++contacts_;
        away_ = force.direction;
        remaining_ = retreatSteps_;
        out.halt = true;
        return out;
    }
    if (force.contact && remaining_ > 0) away_ = force.direction;  // pressed while moving away: along it now
    if (remaining_ > 0) {
        --remaining_;
        out.away = away_;
    }
    return out;
}

}  // namespace sensorplan
