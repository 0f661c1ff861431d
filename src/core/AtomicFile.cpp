#include "sensorplan/core/AtomicFile.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sensorplan/core/Error.h"

namespace sensorplan {

namespace {

// ---- the table of temporaries in flight, read by the signal handler

constexpr std::size_t kSlots = 32;
constexpr std::size_t kPathBytes = 4096;

enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };

struct Slot {
    std::atomic<int> state{kFree};
    char path[kPathBytes] = {};
};

Slot g_slots[kSlots];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads the slots' states");

/// Lists @p path as in flight. @return its slot, or -1 when the table is full or the path too long
/// (the file is still written whole; only a signal would leave it behind).
int registerTemporary(const std::string& path) {
    if (path.size() >= kPathBytes) return -1;
    for (std::size_t i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
        std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
        g_slots[i].state.store(kLive, std::memory_order_release);
        return static_cast<int>(i);
    }
    return -1;
}

void unregisterTemporary(int slot) {
    if (slot >= 0) g_slots[slot].state.store(kFree, std::memory_order_release);
}

extern "C" void removeTemporariesAndReraise(int sig) {
    const int savedErrno = errno;
    for (Slot& s : g_slots)
        if (s.state.load(std::memory_order_acquire) == kLive) ::unlink(s.path);
    errno = savedErrno;
    // SA_RESETHAND restored the default action: the process ends as the signal says.
    ::raise(sig);
}

// ---- writing

std::string errnoText(int e) {
    return std::strerror(e);
}

/// A name beside @p path no run has used: PATH.RANDOM.tmp.
std::string temporaryName(const std::string& path) {
    static const char kDigits[] = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
    thread_local std::mt19937_64 random([] {
        std::random_device device;
        return (static_cast<std::uint64_t>(device()) << 32) ^ device() ^ static_cast<std::uint64_t>(::getpid()) << 16 ^
               static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    }());
    std::string name = path + ".";
    for (int i = 0; i < 12; ++i) name += kDigits[random() % (sizeof kDigits - 1)];
    return name + ".tmp";
}

/// Writes all of @p bytes to @p fd. @return 0, or the errno of the write that failed.
int writeAll(int fd, const std::string& bytes) {
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        if (n == 0) return EIO;
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    return 0;
}

/// The test hook of the interruption and concurrency tests: SENSORPLAN_TEST_WRITE_PAUSE_MS makes
/// every write wait that long between writing its temporary and renaming it.
void pauseForTests() {
    const char* ms = std::getenv("SENSORPLAN_TEST_WRITE_PAUSE_MS");
    if (ms == nullptr || *ms == '\0') return;
    const long n = std::strtol(ms, nullptr, 10);
    if (n > 0 && n <= 60000) std::this_thread::sleep_for(std::chrono::milliseconds(n));
}

/// A device or FIFO written in place. @return false when @p path turned out to be a regular file
/// once opened (it was replaced after the stat): then the caller writes it through a temporary.
bool writeInPlace(const std::string& prefix, const std::string& path, const std::string& bytes) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) throw InputError(prefix + "cannot open it: " + errnoText(errno));
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
        ::close(fd);
        return false;
    }
    const int e = writeAll(fd, bytes);
    ::close(fd);
    if (e != 0) throw InputError(prefix + "writing failed: " + errnoText(e));
    return true;
}

/// Holds SIGINT, SIGTERM and SIGHUP back in this thread while it lives.
class SignalsHeld {
  public:
    SignalsHeld() {
        sigset_t set;
        sigemptyset(&set);
        for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, sig);
        ::pthread_sigmask(SIG_BLOCK, &set, &old_);
    }
    ~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
    SignalsHeld(const SignalsHeld&) = delete;
    SignalsHeld& operator=(const SignalsHeld&) = delete;

  private:
    sigset_t old_{};
};

/// A temporary being written: created exclusively, listed for the signal handler, removed unless
/// renamed.
class Temporary {
  public:
    Temporary(const std::string& prefix, const std::string& path) : prefix_(prefix) {
        for (int attempt = 0; attempt < 100; ++attempt) {
            name_ = temporaryName(path);
            // Created and listed with the cleanup's signals held back: a signal between the two
            // would leave it, and listing it first could unlink a file of that name not ours.
            int e = 0;
            {
                const SignalsHeld held;
                fd_ = ::open(name_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC | O_NOCTTY, 0666);
                e = errno;
                if (fd_ >= 0) slot_ = registerTemporary(name_);
            }
            if (fd_ >= 0) return;
            if (e != EEXIST) {
                const std::filesystem::path folder = std::filesystem::path(path).parent_path();
                throw InputError(prefix_ + "cannot create a file in the folder " +
                                 (folder.empty() ? std::string(".") : folder.string()) + ": " + errnoText(e));
            }
        }
        throw InputError(prefix_ + "cannot create a temporary file beside it (100 names taken)");
    }
    ~Temporary() {
        if (fd_ >= 0) ::close(fd_);
        if (!renamed_) ::unlink(name_.c_str());  // ours: created with O_EXCL
        unregisterTemporary(slot_);
    }
    Temporary(const Temporary&) = delete;
    Temporary& operator=(const Temporary&) = delete;

    void write(const std::string& bytes) {
        const int e = writeAll(fd_, bytes);
        if (e != 0) throw InputError(prefix_ + "writing " + name_ + " failed: " + errnoText(e));
        pauseForTests();
        if (::fsync(fd_) != 0) throw InputError(prefix_ + "writing " + name_ + " failed (fsync): " + errnoText(errno));
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) throw InputError(prefix_ + "writing " + name_ + " failed (close): " + errnoText(errno));
    }

    void renameTo(const std::string& path) {
        if (::rename(name_.c_str(), path.c_str()) != 0)
            throw InputError(prefix_ + "cannot rename " + name_ + " to it: " + errnoText(errno));
        renamed_ = true;
        unregisterTemporary(slot_);
        slot_ = -1;
    }

  private:
    std::string prefix_;
    std::string name_;
    int fd_ = -1;
    int slot_ = -1;
    bool renamed_ = false;
};

/// Makes the rename durable: fsync of the folder (best effort; some file systems refuse it).
void syncFolder(const std::string& path) {
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    (void)::fsync(fd);
    ::close(fd);
}

}  // namespace

void writeFileAtomically(const std::string& label, const std::string& path, const std::string& bytes) {
    const std::string prefix = label + ": ";
    if (path.empty()) throw InputError(prefix + "empty path");
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) throw InputError(prefix + "is a folder");
        if (!S_ISREG(st.st_mode) && writeInPlace(prefix, path, bytes)) return;
    }
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
        throw InputError(prefix + "the folder " + folder.string() + " does not exist");
    Temporary temporary(prefix, path);
    temporary.write(bytes);
    temporary.renameTo(path);
    syncFolder(path);
}

void writeFileAtomically(const std::string& label, const std::string& path,
                         const std::function<void(std::ostream&)>& write) {
    std::ostringstream out;
    write(out);
    writeFileAtomically(label, path, out.str());
}

void installTemporaryFileCleanup() {
    static const bool installed = [] {
        struct sigaction action {};
        action.sa_handler = removeTemporariesAndReraise;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESETHAND;
        for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
            struct sigaction old {};
            // A signal the parent set to be ignored (nohup, a background job's SIGINT) stays ignored.
            if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
            ::sigaction(sig, &action, nullptr);
        }
        return true;
    }();
    (void)installed;
}

std::size_t temporariesInFlight() {
    std::size_t n = 0;
    for (const Slot& s : g_slots)
        if (s.state.load() == kLive) ++n;
    return n;
}

}  // namespace sensorplan
