/// @file The sensorplan command-line tool: parses the command line and runs one subcommand.
/// Every error a user can cause ends with a message on stderr and exit code 2; a bug ends with
/// "internal error: ..." and exit code 1.
#include <exception>
#include <iostream>
#include <new>

#include "CommandLine.h"
#include "OmplLog.h"
#include "Output.h"
#include "sensorplan/core/AtomicFile.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"

namespace {

constexpr int kUsageExit = 2;     ///< the user's input is wrong (InputError, a bad command line)
constexpr int kInternalExit = 1;  ///< a bug of ours, or the machine (out of memory)

}  // namespace

int main(int argc, char** argv) {
    // A user's bad file, option or value is an InputError, thrown where the input is read: exit 2
    // with its message. Anything else is a bug of ours (a broken precondition, a logic_error, a
    // std::invalid_argument from inside the library): exit 1, never blamed on the input.
    // The subcommand runs in this frame's try (no helper between main and Command::run: the arm
    // path's frame count in docs/ARCHITECTURE.md starts here).
    // SIGINT/SIGTERM/SIGHUP during a write: the temporaries in flight are removed, then the
    // signal ends the process as it would have.
    sensorplan::installTemporaryFileCleanup();
    try {
        using namespace sensorplan::cli;
        // OMPL's log: warnings and errors, a message repeated back to back (one per invalid goal
        // state) printed once with its count, when the next comes or as this scope ends.
        FoldedOmplLog omplLog(std::cerr);
        CommandLine commandLine;
        Command* command = nullptr;
        try {
            command = commandLine.parse(argc, argv);
        } catch (const CLI::ParseError& e) {
            // --help and --version exit 0 (printed to stdout); every parse error exits 2.
            const int code = commandLine.exit(e);
            return code == 0 ? 0 : kUsageExit;
        }
        if (command != nullptr) {
            const int code = command->run();
            // A result that never reached stdout (a full device, a closed descriptor) is no success.
            return flushStandardOutput() ? code : kUsageExit;
        }
        std::cerr << "sensorplan: error: a subcommand is required (" << commandLine.commandNames()
                  << "); run 'sensorplan --help'\n";
        return kUsageExit;
    } catch (const sensorplan::InputError& e) {
        // Messages quote bounded prefixes of the user's values; this bounds the rest.
        std::cerr << "sensorplan: error: " << sensorplan::quotedPrefix(e.what(), 4000) << '\n';
        return kUsageExit;
    } catch (const std::bad_alloc&) {
        std::cerr << "sensorplan: error: out of memory\n";
    } catch (const std::exception& e) {
        std::cerr << "sensorplan: internal error: " << e.what() << '\n';
    } catch (...) {
        std::cerr << "sensorplan: internal error: unknown exception\n";
    }
    return kInternalExit;
}
