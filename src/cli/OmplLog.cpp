/// @file See OmplLog.h.
#include "OmplLog.h"

namespace sensorplan::cli {

namespace {

const char* prefix(ompl::msg::LogLevel level) {
    switch (level) {
        case ompl::msg::LOG_DEBUG:
            return "Debug:   ";
        case ompl::msg::LOG_INFO:
            return "Info:    ";
        case ompl::msg::LOG_WARN:
            return "Warning: ";
        default:
            return "Error:   ";
    }
}

}  // namespace

FoldedOmplLog::FoldedOmplLog(std::ostream& out, ompl::msg::LogLevel level) : out_(out) {
    ompl::msg::setLogLevel(level);
    ompl::msg::useOutputHandler(this);
}

FoldedOmplLog::~FoldedOmplLog() {
    ompl::msg::restorePreviousOutputHandler();
    flush();
}

void FoldedOmplLog::log(const std::string& text, ompl::msg::LogLevel level, const char*, int) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (count_ > 0 && text == held_ && level == heldLevel_) {
        ++count_;
        return;
    }
    printHeld();
    held_ = text;
    heldLevel_ = level;
    count_ = 1;
}

void FoldedOmplLog::flush() {
    const std::lock_guard<std::mutex> lock(mutex_);
    printHeld();
}

// @pre mutex_ is held.
void FoldedOmplLog::printHeld() {
    if (count_ == 0) return;
    out_ << prefix(heldLevel_) << held_;
    if (count_ > 1) out_ << " (" << count_ << " times)";
    out_ << '\n';
    out_.flush();
    count_ = 0;
}

}  // namespace sensorplan::cli
