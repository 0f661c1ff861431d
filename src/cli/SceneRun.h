#pragma once
/// @file The CLI's side of an arm run in a scene file (`sensorplan plan`, `cover`, `demo`): naming the
/// planner and the scene, the summary, the JSON (ArmReport.h) and the picture. The run itself is
/// sensorplan/runs/ArmRun.h's.
#include <cstdint>
#include <iosfwd>
#include <string>

#include "sensorplan/runs/ArmRun.h"
#include "sensorplan/scene/Scene.h"
#include "sensorplan/search/Marker.h"
#include "sensorplan/search/Problem.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace sensorplan::cli {

/// The planner named by --planner of `plan` (@p kind find-goal: ours and OMPL's) or `cover`
/// (cover-goal: the registry's cover-goal planners OSP, PDFS, PDFS-FORGET, DStarLite), case-insensitive.
/// The run's one lookup of the name. @throws InputError "--planner \"NAME\": unknown planner for plan;
/// accepted: ..." listing them.
ArmPlanner parseScenePlanner(const std::string& name, ProblemKind kind);

/// Loads the scene a --scene value names (resolveScenePath(): a file or a bundled name), as every
/// subcommand does; @p option names the value in messages. @throws InputError naming the value or the file.
Scene loadSceneArgument(const std::string& scene, const SceneLoadOptions& options = {},
                        const std::string& option = "--scene");

/// The short human-readable summary (sensor-based runs and OMPL's alike).
void printSummary(std::ostream& out, const ArmRunRecord& report, const Scene& scene);

/// --marking of `plan` and `cover`. @throws InputError naming the option and the value.
MarkingKind parseMarkingOption(const std::string& marking);

/// --seed of `plan` and `benchmark` (the subcommands that run OMPL's sampling planners): an integer
/// 1..4294967295 into @p seed. @return the option, to ask whether it was given.
CLI::Option* declareSeedOption(CLI::App& sub, std::uint32_t& seed);

/// Seeds OMPL's random numbers (ompl::RNG::setSeed) with --seed when @p option was given, else with
/// a fresh seed from std::random_device, so that every run has a seed it can report and be repeated
/// with (OMPL's own clock seed is 64 bits wide on Linux, too wide for JSON readers that hold numbers
/// as doubles). OMPL seeds every RNG from one generator, which takes a seed only before the first RNG
/// of the process exists (later it is refused with an error message), so this runs first in a
/// subcommand's run(), before any scene or planner is built. @return the seed set.
std::uint32_t seedOmpl(const CLI::Option* option, std::uint32_t seed);

enum class ReportFormat { Summary, Json };

/// What `plan` and `cover` print: the run's JSON document on one line (armRunJson), or printSummary().
void printSceneRun(std::ostream& out, const ArmRunRecord& report, const Scene& scene, ReportFormat format);

/// The options `plan` and `cover` share, and what both do with them once the run is specified.
struct SceneRunOptions {
    std::string scene;
    std::string planner = "OSP";
    std::string marking = toString(kDefaultMarking);
    std::string picture;
    std::string viewer;
    double viewerMb = 5.0;  ///< --viewer-mb: the page's size budget, MB (ViewerBudget.h)
    bool json = false;
    std::uint64_t memory = 0;  ///< --memory, MiB (MemoryBudget.h)

    /// Declares --scene (required), --planner (described by @p plannerHelp), --marking, --json,
    /// --picture, --viewer, --viewer-mb and --memory on @p sub.
    void declare(CLI::App& sub, const std::string& plannerHelp);
    /// Loads the scene (resolveScenePath), refusing a goal-less one when @p spec is find-goal.
    /// @throws InputError naming the scene file
    Scene loadScene(const ArmRunSpec& spec) const;
    /// Before the run: checks the --picture and --viewer paths, refuses a run of @p spec on @p scene
    /// whose estimated memory exceeds --memory (InputError naming the estimate and the budget), and
    /// gives the run --memory as its limit on growth (spec.memoryLimitBytes).
    void prepareRun(const Scene& scene, ArmRunSpec& spec) const;
    /// Prints @p record, then draws --picture and writes --viewer if given. @return the exit code.
    int print(const Scene& scene, const ArmRunRecord& record) const;
};

}  // namespace sensorplan::cli
