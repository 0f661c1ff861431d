#pragma once
/// @file The sensorplan command line: the top-level app with every subcommand declared, parsed
/// apart from running, so that the parse can be exercised on its own (tests/fuzz/fuzz_cli_args.cpp).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "Command.h"

namespace sensorplan::cli {

/// The app main.cpp runs: the top-level options (--help, --version) and every subcommand's.
class CommandLine {
  public:
    /// Declares the app and all subcommands (grid, demo, plan, ...); runs nothing.
    CommandLine();

    /// Parses @p argv (argv[0] is the program).
    /// @return the subcommand chosen, or nullptr when none was given.
    /// @throws CLI::ParseError for a bad command line, --help or --version (see exit()).
    Command* parse(int argc, const char* const* argv);

    /// Prints @p e as the tool does (--help and --version to stdout, errors to stderr).
    /// @return CLI11's exit code: 0 for --help and --version.
    int exit(const CLI::ParseError& e);

    /// The subcommands' names, comma separated ("grid, demo, ...").
    std::string commandNames() const;

  private:
    CLI::App app_;
    std::vector<std::pair<std::unique_ptr<Command>, CLI::App*>> commands_;
};

}  // namespace sensorplan::cli
