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
    if (force.contact && remaining_ == 0) {
        ++contacts_;
        away_ = force.direction;
        remaining_ = retreatSteps_;
        out.halt = true;
        return out;
    }
    if (force.contact) {  // still pressed while moving away: away along the force now felt, for longer
        away_ = force.direction;
        remaining_ = retreatSteps_;
    }
    if (remaining_ > 0) {
        --remaining_;
        out.away = away_;
    }
    return out;
}

}  // namespace sensorplan
