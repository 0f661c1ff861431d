#pragma once
/// @file Where the bundled environments/ folder (maps, scenes, meshes) is found at run time.
#include <string>

namespace sensorplan::cli {

/// The bundled environments/ folder, the first of:
/// 1. $SENSORPLAN_DATA (must then name an existing folder; nothing else is tried),
/// 2. next to the executable: ../../environments (build/bin/sensorplan in the source tree) or
///    ../share/sensorplan/environments (an installed bin/sensorplan),
/// 3. SENSORPLAN_SOURCE_DIR/environments when the build compiled the source path in.
/// @throws InputError naming every place tried.
std::string dataDirectory();

}  // namespace sensorplan::cli
