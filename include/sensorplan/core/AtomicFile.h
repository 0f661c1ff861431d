#pragma once
/// @file The one writer of every file sensorplan writes: whole or not at all, never through a
/// planted link, never shared with another process.
///
/// A regular file (or a new one) PATH is written to a fresh temporary in PATH's folder, created
/// exclusively (`O_CREAT|O_EXCL|O_NOFOLLOW`, a name no run used before: PATH.RANDOM.tmp), written,
/// `fsync`ed and renamed over PATH. A link or file planted at any temporary name is never opened,
/// never removed; two processes writing one PATH each write their own temporary, so the last
/// rename wins and PATH is always one of them, whole. An existing PATH that is no regular file (a
/// device, a FIFO: /dev/stdout, /dev/full) is written in place, as a rename would replace the node.
///
/// Temporaries in flight are listed in a fixed table: the handler installTemporaryFileCleanup()
/// installs for SIGINT, SIGTERM (and SIGHUP) unlinks them and re-raises the signal, so a killed run
/// leaves none.
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>

namespace sensorplan {

/// Writes @p bytes to @p path as the file comment says.
/// @param label what names the output in messages, e.g. `--log "out.log"` or `picture "a.png"`.
/// @throws InputError "LABEL: REASON" for a folder, a missing folder, a folder we may not write in,
///         a full device or a failed write, fsync or rename; no temporary is left behind.
void writeFileAtomically(const std::string& label, const std::string& path, const std::string& bytes);

/// Writes what @p write puts on the stream to @p path, as writeFileAtomically.
/// @throws InputError as writeFileAtomically; what @p write throws passes through (nothing written).
void writeFileAtomically(const std::string& label, const std::string& path,
                         const std::function<void(std::ostream&)>& write);

/// Installs, once per process, the SIGINT/SIGTERM/SIGHUP handler that unlinks the temporaries in
/// flight and then re-raises the signal with its default action (so the exit status still says
/// "killed by SIGTERM"). Async-signal-safe: it only reads a fixed table and calls unlink(2).
void installTemporaryFileCleanup();

/// How many temporaries are being written now (for tests).
std::size_t temporariesInFlight();

}  // namespace sensorplan
