#pragma once
/// @file Scratch folders for tests: unique to the process and to each request, so tests running side
/// by side (ctest -j, two build trees, two users) never share or delete one another's files.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <system_error>

namespace sensorplan::testing {

/// A new empty folder under the system's temporary directory, named
/// sensorplan-<tag>-<pid>-<n> (n counts up until the name is free), removed with everything in it
/// when the object is destroyed.
class ScratchDir {
  public:
    explicit ScratchDir(const std::string& tag) {
        static std::atomic<unsigned> counter{0};
        const std::filesystem::path tmp = std::filesystem::temp_directory_path();
        for (;;) {
            path_ = tmp / ("sensorplan-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
            if (std::filesystem::create_directory(path_)) break;  // false: the name was taken
        }
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  private:
    std::filesystem::path path_;
};

}  // namespace sensorplan::testing
