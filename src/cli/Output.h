#pragma once
/// @file Writing the CLI's output files and checking its time budgets: every write is checked and
/// reported (exit 2 naming the option, the path and the reason), never a silent success.
#include <functional>
#include <iosfwd>
#include <string>

namespace sensorplan::cli {

/// Writes @p path through @p write, by writeFileAtomically (sensorplan/core/AtomicFile.h): a
/// regular file (or a new one) through a fresh temporary beside it, created exclusively and renamed
/// over it, so an interrupted run or a concurrent writer never leaves half a file and a link planted
/// beside it is never followed; a device or FIFO (/dev/stdout, /dev/full) is written in place.
/// @throws InputError "OPTION \"PATH\": REASON" for a folder, a missing folder, a full device, or a
///         failed write or rename; no temporary is left behind.
void writeOutputFile(const std::string& option, const std::string& path,
                     const std::function<void(std::ostream&)>& write);

/// Before a long run: refuses a @p path that is a folder, or in a folder that does not exist, so
/// the run is not wasted on an output that cannot be written.
/// @throws InputError "OPTION \"PATH\": REASON"
void checkOutputPath(const std::string& option, const std::string& path);

/// The longest time budget an option takes (s): OMPL converts budgets to chrono durations, and
/// from about 9.2e9 s they overflow (RRTConnect then stopped after 4 ms with an approximate path).
inline constexpr double kMaxSeconds = 1e6;

/// @p seconds if it is finite, positive and at most kMaxSeconds.
/// @throws InputError "OPTION VALUE: ..." otherwise.
double checkedSeconds(const std::string& option, double seconds);

/// Flushes stdout. @return false, with a message on stderr naming the reason, when writing to it
/// failed (a full device, a closed descriptor).
bool flushStandardOutput();

}  // namespace sensorplan::cli
