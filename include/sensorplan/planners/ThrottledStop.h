#pragma once
/// @file A search's stop condition asked at most once per interval of steady time.
#include <chrono>
#include <functional>
#include <utility>

namespace sensorplan {

/// Wraps a stop condition so that the wrapped one is asked on the first call and then only once
/// @p interval has passed since it was last asked; in between the answer is false. Once it said
/// true, true stays the answer without asking again.
///
/// Why: the agents ask before every move and the markers every 1,024 expansions, and a caller's
/// termination condition may be a system call: bench/se2_defaults reads the process's CPU clock,
/// about 1.5 us a call on this project's virtual machines, and its 544 calls were 15% of an OSP
/// solve of 5.5 ms on room-3-boxes. A steady clock reading costs a fraction of that, and a stop
/// is seen at most @p interval (plus the move under way) late.
class ThrottledStop {
  public:
    /// The interval the sensor-based planners use: a stop comes at most 0.1 ms late.
    static constexpr std::chrono::microseconds kInterval{100};

    explicit ThrottledStop(std::function<bool()> stop, std::chrono::steady_clock::duration interval = kInterval)
        : stop_(std::move(stop)), interval_(interval) {}

    bool operator()() {
        if (stopped_) return true;
        const auto now = std::chrono::steady_clock::now();
        if (asked_ && now - last_ < interval_) return false;
        asked_ = true;
        last_ = now;
        stopped_ = stop_();
        return stopped_;
    }

  private:
    std::function<bool()> stop_;
    std::chrono::steady_clock::duration interval_;
    std::chrono::steady_clock::time_point last_{};
    bool asked_ = false;
    bool stopped_ = false;
};

}  // namespace sensorplan
