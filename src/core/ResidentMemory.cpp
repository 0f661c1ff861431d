#include "sensorplan/core/ResidentMemory.h"

#include <cstdlib>

#include <fcntl.h>
#include <unistd.h>

namespace sensorplan {

// Read with open/read/close into a buffer on the stack, not stdio. Why: the planner reads this at
// the start of every solve, and fopen's FILE and buffer (fresh heap pages) and fscanf's parser
// (fresh code pages) made the first read in a new process 0.41 ms, now 0.13 (medians in forked
// children on this project's virtual machines; bench/se2_defaults runs each solve so, of 3 to 6 ms).
std::optional<std::uint64_t> residentBytes() {
    const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
    if (fd < 0) return std::nullopt;
    char text[128];
    const ssize_t got = ::read(fd, text, sizeof text - 1);
    ::close(fd);
    if (got <= 0) return std::nullopt;
    text[got] = '\0';
    // "size resident shared ...", in pages: the second field.
    char* end = nullptr;
    (void)std::strtoull(text, &end, 10);
    if (end == text) return std::nullopt;
    const char* second = end;
    const unsigned long long resident = std::strtoull(second, &end, 10);
    const long page = ::sysconf(_SC_PAGESIZE);
    if (end == second || page <= 0) return std::nullopt;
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
