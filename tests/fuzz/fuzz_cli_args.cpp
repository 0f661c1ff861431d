/// @file libFuzzer target: the CLI's argument parsing (CommandLine::parse: CLI11 and every subcommand's
/// options and validators), parse only: no subcommand runs.
///
/// Input: the words after "sensorplan". With a NUL byte in it, NUL separates the words (so a word may
/// be empty or hold spaces); without, runs of spaces, tabs and newlines do. At most 256 words.
#include <cstdint>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "FuzzSupport.h"
#include "sensorplan/core/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace sensorplan;
    const std::string input(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> words{"sensorplan"};
    if (input.find('\0') != std::string::npos) {
        std::size_t from = 0;
        for (std::size_t at; (at = input.find('\0', from)) != std::string::npos; from = at + 1)
            words.push_back(input.substr(from, at - from));
        words.push_back(input.substr(from));
    } else {
        const char* const space = " \t\n\r";
        for (std::size_t from = input.find_first_not_of(space); from != std::string::npos;) {
            const std::size_t end = input.find_first_of(space, from);
            words.push_back(input.substr(from, end == std::string::npos ? std::string::npos : end - from));
            from = end == std::string::npos ? end : input.find_first_not_of(space, end);
        }
    }
    if (words.size() > 257) return 0;
    std::vector<const char*> argv;
    for (const std::string& w : words) argv.push_back(w.c_str());
    try {
        cli::CommandLine commandLine;
        commandLine.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError&) {
        // a bad command line, --help or --version: the tool prints it and exits 2 (or 0)
    } catch (const InputError&) {
        // the clean refusal
    } catch (const std::exception& e) {
        fuzz::internalError(e);
    }
    return 0;
}
