#pragma once
/// @file The viewer's page template, src/cli/viewer.html, compiled in by CMake (ViewerPage.cpp.in).

namespace sensorplan::cli {

/// Where viewerPage() puts the run's JSON in the template.
inline constexpr const char* kViewerDataPlaceholder = "__SENSORPLAN_RUN_DATA__";

/// The text of src/cli/viewer.html as it was when the tool was built.
const char* viewerPageTemplate();

}  // namespace sensorplan::cli
