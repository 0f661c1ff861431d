#include "Output.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include <fcntl.h>
#include <unistd.h>

#include "sensorplan/core/AtomicFile.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"

namespace sensorplan::cli {

void checkOutputPath(const std::string& option, const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw InputError(option + " \"" + path + "\": is a folder");
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty() && !fs::is_directory(parent, ec))
        throw InputError(option + " \"" + path + "\": the folder " + parent.string() + " does not exist");
}

void writeOutputFile(const std::string& option, const std::string& path,
                     const std::function<void(std::ostream&)>& write) {
    writeFileAtomically(option + " \"" + path + "\"", path, write);
}

double checkedSeconds(const std::string& option, double seconds) {
    if (!std::isfinite(seconds) || !(seconds > 0) || seconds > kMaxSeconds)
        throw InputError(option + " " + formatNumber(seconds) + ": must be a positive number of seconds, at most " +
                         formatNumber(kMaxSeconds));
    return seconds;
}

bool flushStandardOutput() {
    errno = 0;
    std::cout.flush();
    const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
    if (!failed) return true;
    // The write that failed may have been long before (a full buffer): name what can be named.
    std::string reason;
    if (::fcntl(STDOUT_FILENO, F_GETFD) == -1)
        reason = "it is closed";
    else if (errno != 0)
        reason = std::strerror(errno);
    else
        reason = "a write failed (is the device full?)";
    std::cerr << "sensorplan: error: cannot write to standard output: " << reason << '\n';
    return false;
}

}  // namespace sensorplan::cli
