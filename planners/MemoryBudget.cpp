#include "MemoryBudget.h"

#include <cstdio>

#include <unistd.h>

namespace sensorplan {

MemoryBudget::MemoryBudget(std::uint64_t bytes) : atStart_(residentBytes()), budget_(bytes) {}

bool MemoryBudget::poll() {
    if (!atStart_ || exceeded_ || (++polls_ & 63u) != 0) return exceeded_;
    const std::uint64_t now = residentBytes().value_or(*atStart_);
    grown_ = now > *atStart_ ? now - *atStart_ : 0;
    exceeded_ = grown_ > budget_;
    return exceeded_;
}

ompl::base::PlannerTerminationCondition MemoryBudget::stopWith(const ompl::base::PlannerTerminationCondition& ptc) {
    return ompl::base::plannerOrTerminationCondition(
        ptc, ompl::base::PlannerTerminationCondition([this] { return poll(); }));
}

std::optional<std::uint64_t> MemoryBudget::residentBytes() {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    if (f == nullptr) return std::nullopt;
    unsigned long long size = 0, resident = 0;
    const int read = std::fscanf(f, "%llu %llu", &size, &resident);
    std::fclose(f);
    const long page = ::sysconf(_SC_PAGESIZE);
    if (read != 2 || page <= 0) return std::nullopt;
    return static_cast<std::uint64_t>(resident) * static_cast<std::uint64_t>(page);
}

}  // namespace sensorplan
