#pragma once
/// @file OMPL's log as the CLI shows it: warnings and errors only (OMPL's own default is LOG_DEBUG),
/// and a run of one repeated message (OMPL warns once per invalid goal state) folded into one line
/// with its count.
#include <ompl/util/Console.h>

#include <mutex>
#include <ostream>
#include <string>

namespace sensorplan::cli {

/// Installed for its lifetime as OMPL's output handler (the previous one restored after). Messages
/// go to @p out as "Warning: TEXT", "Error: TEXT", "Info: TEXT", "Debug: TEXT"; a message repeated
/// back to back is held and printed once, "TEXT (N times)", when another comes or at the end.
/// Thread-safe (OMPL may log from planner threads).
class FoldedOmplLog : public ompl::msg::OutputHandler {
  public:
    /// Sets OMPL's log level to @p level.
    explicit FoldedOmplLog(std::ostream& out, ompl::msg::LogLevel level = ompl::msg::LOG_WARN);
    ~FoldedOmplLog() override;
    FoldedOmplLog(const FoldedOmplLog&) = delete;
    FoldedOmplLog& operator=(const FoldedOmplLog&) = delete;

    void log(const std::string& text, ompl::msg::LogLevel level, const char* filename, int line) override;
    /// Prints the message held, if any.
    void flush();

  private:
    void printHeld();

    std::ostream& out_;
    std::mutex mutex_;
    std::string held_;
    ompl::msg::LogLevel heldLevel_ = ompl::msg::LOG_WARN;
    std::size_t count_ = 0;
};

}  // namespace sensorplan::cli
