#pragma once
/// @file A memory budget as a stop condition: composed with a solve's termination condition.
#include <cstdint>
#include <optional>

#include <ompl/base/PlannerTerminationCondition.h>

namespace sensorplan {

/// How far the process's resident memory may grow from now on. Resident memory, not the
/// allocator's own count: it is what the machine runs out of, and it is read the same way under
/// any allocator (glibc's mallinfo2 reads zero under AddressSanitizer, whose allocator replaces
/// glibc's). It is the process's, so searches side by side in one process count each other's
/// growth. Where it cannot be read (no /proc) there is no budget.
class MemoryBudget {
  public:
    /// Reads the resident memory now: growth is measured from here.
    explicit MemoryBudget(std::uint64_t bytes);

    /// True once the growth exceeded the budget; reads /proc/self/statm (microseconds) at every
    /// 64th call only, and stays true once it was.
    bool poll();
    /// What the last poll() said.
    bool exceeded() const { return exceeded_; }
    /// A termination condition true when @p ptc is or the budget is exceeded (the budget polled only
    /// while @p ptc is false). @pre this budget outlives it
    ompl::base::PlannerTerminationCondition stopWith(const ompl::base::PlannerTerminationCondition& ptc);
    /// The growth measured at the last reading.
    std::uint64_t grownBytes() const { return grown_; }

    /// Bytes of the process resident in memory (Linux's /proc/self/statm), or nothing where it
    /// cannot be read.
    static std::optional<std::uint64_t> residentBytes();

  private:
    std::optional<std::uint64_t> atStart_;
    std::uint64_t budget_;
    std::uint64_t polls_ = 0, grown_ = 0;
    bool exceeded_ = false;
};

}  // namespace sensorplan
