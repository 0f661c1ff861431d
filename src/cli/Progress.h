#pragma once
/// @file The one-line progress indicator of a long sensor-based run (`grid`, `plan`, `cover`): moves,
/// failed moves, marks, goal cells covered, elapsed time, redrawn on stderr while the run goes on.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "sensorplan/search/SearchResult.h"

namespace sensorplan::cli {

/// Draws "LABEL: M moves, F failed, K marks, cells C/T, S s" on stderr about four times a second
/// from a thread of its own, reading the run's atomic counters (SearchProgress): the agent's loop
/// only stores its counters, it never draws or reads a clock for the line. The line is drawn only
/// when stderr is a terminal, or when the environment says SENSORPLAN_PROGRESS=1 (tests;
/// SENSORPLAN_PROGRESS=0 turns it off on a terminal too); otherwise nothing is drawn and no thread
/// is started.
class ProgressLine {
  public:
    /// @p label names the run ("cover OSP"); @p cells the cells of a cover-goal run, which the line
    /// counts those reached as goals against, the start's included (0: the line shows no cells, as
    /// for a find-goal run). @p applies false: no line whatever stderr is (a run without counters,
    /// one of OMPL's planners).
    ProgressLine(std::string label, std::uint64_t cells, bool applies = true);
    ~ProgressLine();
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    /// The counters the run should keep (SearchOptions::progress), or null when no line is drawn.
    SearchProgress* counters() { return enabled_ ? &counters_ : nullptr; }
    /// Draws the last line and ends it with a newline (before the result is printed); idempotent.
    void finish();

    /// Whether a line is drawn: SENSORPLAN_PROGRESS=1 or 0 if set, else isatty(stderr).
    static bool wanted();

  private:
    void draw();

    std::string label_;
    std::uint64_t cells_;
    bool enabled_;
    SearchProgress counters_;
    std::chrono::steady_clock::time_point started_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool done_ = false;
    std::thread drawer_;
};

}  // namespace sensorplan::cli
