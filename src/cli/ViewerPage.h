#pragma once
/// @file The viewer's page template, src/cli/viewer.html, and the 3-D view's library (Debian's
/// libjs-three: three.min.js and its OrbitControls), compiled in by CMake (ViewerPage.cpp.in).

namespace sensorplan::cli {

/// Where viewerPage() puts the run's JSON in the template.
inline constexpr const char* kViewerDataPlaceholder = "__SENSORPLAN_RUN_DATA__";
/// Where viewerPage() puts viewerLibrary() in the template (after the data): scene pages only.
inline constexpr const char* kViewerLibraryPlaceholder = "__SENSORPLAN_3D_LIBRARY__";

/// The text of src/cli/viewer.html as it was when the tool was built.
const char* viewerPageTemplate();

/// three.min.js and examples/js/controls/OrbitControls.js of the libjs-three the tool was built with,
/// then src/cli/viewer3d.js (the page's 3-D view).
const char* viewerLibrary();

/// The version of three.js in viewerLibrary() (its REVISION, e.g. "111").
const char* viewerLibraryRevision();

}  // namespace sensorplan::cli
