#pragma once
/// @file How much of the process is resident in memory, and a limit on its growth polled as a run
/// goes: the OMPL planner's memory_budget and the CLI's --memory on an arm run.
#include <cstdint>
#include <optional>

namespace sensorplan {

/// Bytes of the process resident in memory (Linux's /proc/self/statm), or nothing where it cannot be
/// read. Resident memory, not the allocator's own count: it is what the machine runs out of, and it
/// is read the same way under any allocator (glibc's mallinfo2 reads zero under AddressSanitizer,
/// whose allocator replaces glibc's).
std::optional<std::uint64_t> residentBytes();

/// How far the process's resident memory may grow from its construction on. It is the process's, so
/// runs side by side in one process count each other's growth. Where residentBytes() cannot be read
/// there is no limit.
class ResidentGrowthLimit {
  public:
    /// Reads the resident memory now: growth is measured from here.
    explicit ResidentGrowthLimit(std::uint64_t bytes);

    /// True once the growth exceeded the limit; reads /proc/self/statm (microseconds) at every 64th
    /// call only, and stays true once it was.
    bool poll();
    /// What the last poll() said.
    bool exceeded() const { return exceeded_; }
    /// The growth measured at the last reading.
    std::uint64_t grownBytes() const { return grown_; }
    std::uint64_t limitBytes() const { return limit_; }

  private:
    std::optional<std::uint64_t> atStart_;
    std::uint64_t limit_;
    std::uint64_t polls_ = 0, grown_ = 0;
    bool exceeded_ = false;
};

}  // namespace sensorplan
