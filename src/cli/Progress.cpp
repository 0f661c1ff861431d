#include "Progress.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace sensorplan::cli {

bool ProgressLine::wanted() {
    if (const char* forced = std::getenv("SENSORPLAN_PROGRESS"); forced && *forced)
        return std::strcmp(forced, "0") != 0;
    return isatty(STDERR_FILENO) != 0;
}

ProgressLine::ProgressLine(std::string label, std::uint64_t cells, bool applies)
    : label_(std::move(label)),
      cells_(cells),
      enabled_(applies && wanted()),
      started_(std::chrono::steady_clock::now()) {
    if (!enabled_) return;
    drawer_ = std::thread([this] {
        std::unique_lock<std::mutex> lock(mutex_);
        while (!wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return done_; })) draw();
    });
}

ProgressLine::~ProgressLine() {
    finish();
}

void ProgressLine::finish() {
    if (!enabled_) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (done_) return;
        done_ = true;
    }
    wake_.notify_all();
    drawer_.join();
    draw();
    std::fputc('\n', stderr);
    std::fflush(stderr);
}

void ProgressLine::draw() {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    char cells[64] = "";
    if (cells_ > 0)
        std::snprintf(cells, sizeof cells, ", cells %llu/%llu",
                      static_cast<unsigned long long>(counters_.goalsReached.load() + 1),
                      static_cast<unsigned long long>(cells_));
    // "\r" and a clear to the end of the line: the line is redrawn in place.
    std::fprintf(stderr, "\r%s: %llu moves, %llu failed, %llu marks%s, %.1f s\033[K", label_.c_str(),
                 static_cast<unsigned long long>(counters_.moves.load()),
                 static_cast<unsigned long long>(counters_.failedMoves.load()),
                 static_cast<unsigned long long>(counters_.marks.load()), cells, seconds);
    std::fflush(stderr);
}

}  // namespace sensorplan::cli
