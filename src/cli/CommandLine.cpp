#include "CommandLine.h"

#include "ReproduceCommand.h"

#ifndef SENSORPLAN_VERSION
#define SENSORPLAN_VERSION "unknown"
#endif

namespace sensorplan::cli {

CommandLine::CommandLine()
    : app_(
          "sensorplan: sensor-based motion planning (OSP, P-DFS, DFS, cell-closing coverage) after\n"
          "\"Toward Autonomous Cleaning with Manipulator Arms\".") {
    app_.name("sensorplan");
    app_.set_version_flag("--version", std::string("sensorplan ") + SENSORPLAN_VERSION);
    // No require_subcommand(): CLI11 would then report "A subcommand is required" even for an
    // unknown one, instead of naming it.
    app_.failure_message([](const CLI::App*, const CLI::Error& e) {
        return std::string("sensorplan: error: ") + e.what() + "\nRun with --help for more information.\n";
    });
    app_.footer("Run 'sensorplan SUBCOMMAND --help' for the options of one subcommand.");
    for (auto make : {makeGridCommand, makeDemoCommand, makePlanCommand, makeCoverCommand, makeBenchmarkCommand,
                      makeReproduceCommand, makeSceneCommand, makeReactiveCommand}) {
        std::unique_ptr<Command> command = make();
        CLI::App* sub = command->add(app_);
        commands_.emplace_back(std::move(command), sub);
    }
}

Command* CommandLine::parse(int argc, const char* const* argv) {
    app_.parse(argc, argv);
    for (auto& [command, sub] : commands_)
        if (sub->parsed()) return command.get();
    return nullptr;
}

int CommandLine::exit(const CLI::ParseError& e) {
    return app_.exit(e);
}

std::string CommandLine::commandNames() const {
    std::string names;
    for (const auto& [command, sub] : commands_) names += (names.empty() ? "" : ", ") + sub->get_name();
    return names;
}

}  // namespace sensorplan::cli
