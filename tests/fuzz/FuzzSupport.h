#pragma once
/// @file What the fuzz targets share: a scratch folder of the process's own for inputs that the
/// library reads from files (meshes, URDFs), and the one way a finding is reported.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace sensorplan::fuzz {

/// SceneLoadOptions::maxGraphVertices of the scene targets: under libFuzzer's instrumentation and
/// ASan, Eigen's forward kinematics runs a few hundred times slower than in Release, and the task map
/// of a full-size lattice (millions of vertices, fine in Release) would take minutes. The bundled
/// scenes hold up to 5,600 vertices on sheets and small lattices.
constexpr std::uint64_t kMaxGraphVertices = 20000;

/// ${TMPDIR:-/tmp}/sensorplan-fuzz-TARGET-PID, made on first use and removed at exit: several fuzz
/// jobs (libFuzzer's -jobs, -fork) may run at once, each writes its own files.
inline const std::filesystem::path& scratchFolder(const char* target) {
    // Never destroyed: the exit handler that removes it runs after static destructors would have.
    static const std::filesystem::path* const folder = [target] {
        const char* tmp = std::getenv("TMPDIR");
        auto* f =
            new std::filesystem::path(std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
                                      ("sensorplan-fuzz-" + std::string(target) + "-" + std::to_string(::getpid())));
        std::filesystem::create_directories(*f);
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(*folder, ec);
        });
        return f;
    }();
    return *folder;
}

/// Writes @p size bytes at @p data to @p path (replacing it).
inline void writeFile(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out.flush()) {
        std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
        std::abort();
    }
}

/// A finding that is no sanitizer report: an exception other than the clean refusal (what the CLI
/// would print as "internal error"). Aborts, so libFuzzer saves the input as a crash.
[[noreturn]] inline void internalError(const std::exception& e) {
    std::fprintf(stderr, "fuzz: internal error (an exception that is no InputError): %s\n", e.what());
    std::abort();
}

}  // namespace sensorplan::fuzz
