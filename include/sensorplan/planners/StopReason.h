#pragma once
/// @file Why a sensor-based planner's solve() stopped: the "stop_reason ENUM" planner-data property
/// beside OMPL's status (which on OMPL 1.5 says ABORT for three different things).
#include <array>
#include <string>

namespace sensorplan {

/// The values are the property's (stable: new reasons are appended).
enum class StopReason {
    None = 0,               ///< no solve() yet
    Solved = 1,             ///< EXACT_SOLUTION: a goal reached, or the cover goal covered
    ProvedUnreachable = 2,  ///< the search proved no goal reachable on this graph (kUnreachableStatus)
    MemoryBudget = 3,       ///< ABORT: the process's resident memory outgrew `memory_budget` during the search
    LatticeTooLarge = 4,    ///< ABORT: `steps_per_joint` gives a lattice too large to number or to enumerate
    Timeout = 5,            ///< TIMEOUT: the termination condition fired
    InvalidStart = 6,       ///< INVALID_START
    InvalidGoal = 7,        ///< INVALID_GOAL or UNRECOGNIZED_GOAL_TYPE
    BadInput = 8,           ///< ABORT: a user graph or problem definition that cannot be searched (logged)
};

/// The names, indexed by value: "none", "solved", "proved_unreachable", "memory_budget",
/// "lattice_too_large", "timeout", "invalid_start", "invalid_goal", "bad_input".
inline const std::array<const char*, 9>& stopReasonNames() {
    static const std::array<const char*, 9> names{
        "none",    "solved",        "proved_unreachable", "memory_budget", "lattice_too_large",
        "timeout", "invalid_start", "invalid_goal",       "bad_input"};
    return names;
}

inline std::string toString(StopReason reason) {
    return stopReasonNames().at(static_cast<std::size_t>(reason));
}

/// The enum line a Planner Arena log needs to show the names (OMPL's Benchmark declares only
/// "status"): "stop_reason|none|solved|...".
inline std::string stopReasonEnumLine() {
    std::string line = "stop_reason";
    for (const char* name : stopReasonNames()) line += std::string("|") + name;
    return line;
}

}  // namespace sensorplan
