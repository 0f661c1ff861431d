#pragma once
/// @file One subcommand of the sensorplan tool; main.cpp registers each and runs the one parsed.
#include <memory>

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace sensorplan::cli {

/// For options naming an output file or folder: an explicit empty name ("--picture ''") is refused
/// with exit 2; it would otherwise read as "not given", and the command would exit 0 without writing.
CLI::Validator nonEmptyPath();

/// CLI::Range(lo, hi) for a floating-point option that also refuses NaN, which CLI11's range check lets
/// through (every comparison with NaN is false): "--rate nan" ended as an internal error. Same help text.
CLI::Validator finiteRange(double lo, double hi);

/// A subcommand (grid, demo, ...). add() declares the subcommand and its options on the
/// top-level app; after a successful parse main calls run() on the one that was chosen.
/// Bad values found in run() throw sensorplan::InputError naming the option and the value;
/// main turns that into a message on stderr and exit code 2; any other exception is a bug
/// (exit code 1, "internal error").
class Command {
  public:
    virtual ~Command() = default;
    /// Declares the subcommand on @p app. @return the subcommand, owned by @p app.
    virtual CLI::App* add(CLI::App& app) = 0;
    /// @return the process exit code.
    virtual int run() = 0;
};

std::unique_ptr<Command> makeGridCommand();
std::unique_ptr<Command> makeDemoCommand();
std::unique_ptr<Command> makePlanCommand();
std::unique_ptr<Command> makeCoverCommand();
std::unique_ptr<Command> makeBenchmarkCommand();
std::unique_ptr<Command> makeSceneCommand();
std::unique_ptr<Command> makeReactiveCommand();

}  // namespace sensorplan::cli
