#include "Output.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fcntl.h>
#include <unistd.h>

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
    namespace fs = std::filesystem;
    const std::string prefix = option + " \"" + path + "\": ";
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (fs::is_directory(st)) throw InputError(prefix + "is a folder");
    if (fs::exists(st) && !fs::is_regular_file(st)) {
        // A device or FIFO: written in place (a rename would replace the device node).
        std::ofstream out(path, std::ios::binary);
        if (!out) throw InputError(prefix + "cannot open it: " + std::strerror(errno));
        write(out);
        out.flush();
        if (!out) throw InputError(prefix + "writing failed: " + std::strerror(errno));
        return;
    }
    checkOutputPath(option, path);  // a missing folder (a folder as the path was refused above)
    const std::string tmp = path + ".tmp";
    auto fail = [&](const std::string& reason) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw InputError(prefix + reason);
    };
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) fail("cannot write " + tmp + ": " + std::strerror(errno));
        write(out);
        out.close();
        if (!out) fail("writing " + tmp + " failed: " + std::strerror(errno));
    }
    fs::rename(tmp, path, ec);
    if (ec) fail("cannot rename " + tmp + " to it: " + ec.message());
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
