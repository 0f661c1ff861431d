#include "sensorplan/core/ResidentMemory.h"

#include <cstdio>

#include <unistd.h>

namespace sensorplan {

std::optional<std::uint64_t> residentBytes() {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    if (f == nullptr) return std::nullopt;
    unsigned long long size = 0, resident = 0;
    const int read = std::fscanf(f, "%llu %llu", &size, &resident);
    std::fclose(f);
    const long page = ::sysconf(_SC_PAGESIZE);
    if (read != 2 || page <= 0) return std::nullopt;
    return static_cast<std::uint64_t>(resident) * static_cast<std::uint64_t>(page);
}

ResidentGrowthLimit::ResidentGrowthLimit(std::uint64_t bytes) : atStart_(residentBytes()), limit_(bytes) {}

bool ResidentGrowthLimit::poll() {
    if (!atStart_ || exceeded_ || (++polls_ & 63u) != 0) return exceeded_;
    const std::uint64_t now = residentBytes().value_or(*atStart_);
    grown_ = now > *atStart_ ? now - *atStart_ : 0;
    exceeded_ = grown_ > limit_;
    return exceeded_;
}

}  // namespace sensorplan
