#pragma once
/// @file Where the bundled environments/ folder (maps, scenes, meshes) is found at run time.
#include <string>
#include <vector>

namespace sensorplan::cli {

/// The bundled environments/ folder, the first of:
/// 1. $SENSORPLAN_DATA (must then name an existing folder; nothing else is tried),
/// 2. next to the executable: ../../environments (build/bin/sensorplan in the source tree) or
///    ../share/sensorplan/environments (an installed bin/sensorplan),
/// 3. SENSORPLAN_SOURCE_DIR/environments when the build compiled the source path in.
/// @throws InputError naming every place tried.
std::string dataDirectory();

/// The one resolver of every scene argument (`--scene` of plan, cover, benchmark, demo and the
/// argument of `scene check`): an existing path is used as given, and so is anything with a '/' in
/// it (loading it then names the missing file); a bare name that is not a file is a bundled scene,
/// dataDirectory()/NAME, dataDirectory()/NAME.yaml, or the same in dataDirectory()/arms/ (the
/// real-arm scenes).
/// @throws InputError "OPTION NAME: no such file and no bundled scene of that name (bundled: ...)".
std::string resolveScenePath(const std::string& scene, const std::string& option = "--scene");

/// The bundled scene names (environments/*.yaml and environments/arms/*.yaml without the
/// extension), sorted; empty when the folder cannot be found.
std::vector<std::string> bundledSceneNames();

}  // namespace sensorplan::cli
