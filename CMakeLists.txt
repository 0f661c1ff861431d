cmake_minimum_required(VERSION 3.16)
project(sensorplan VERSION 0.1.0 LANGUAGES CXX)

# Release unless the user chose otherwise: the benchmarks and the CLI are meant to be fast.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SENSORPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SENSORPLAN_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wunused -Wshadow)

# libFuzzer targets (tests/fuzz, docs/FUZZING.md; scripts/fuzz_suite.sh configures, builds and runs
# them): clang only. Every library is then compiled with libFuzzer's coverage instrumentation and
# ASan + UBSan; only the fuzz programs link libFuzzer itself (-fsanitize=fuzzer, tests/fuzz).
option(SENSORPLAN_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(SENSORPLAN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SENSORPLAN_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- core: types and text (core/), graphs, knowledge, marking, agents, kinematics, configuration graphs
# (cspace/), map files. Knows nothing of FCL or OMPL.
file(GLOB_RECURSE SENSORPLAN_CORE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/core/*.cpp ${PROJECT_SOURCE_DIR}/src/graph/*.cpp ${PROJECT_SOURCE_DIR}/src/search/*.cpp
  ${PROJECT_SOURCE_DIR}/src/kinematics/*.cpp ${PROJECT_SOURCE_DIR}/src/cspace/*.cpp ${PROJECT_SOURCE_DIR}/src/io/*.cpp)
add_library(sensorplan_core ${SENSORPLAN_CORE_SOURCES})
target_include_directories(sensorplan_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(sensorplan_core PUBLIC Eigen3::Eigen)
set_target_properties(sensorplan_core PROPERTIES EXPORT_NAME core)
add_library(sensorplan::core ALIAS sensorplan_core)

# --- planners (sensorplan::planners): the OMPL planners OSP, PDFS, DFS, their goals, the planner
# registry, on top of core. OMPL, Eigen and Boost only: never FCL, assimp or yaml-cpp.
find_package(ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
# Debian's omplConfig gives only variables (OMPL_INCLUDE_DIRS, OMPL_LIBRARIES), no target. In this
# build sensorplan_ompl carries them; an installed package links sensorplan::ompl instead, which
# its config file makes from the user's own find_package(ompl) (cmake/sensorplanConfig.cmake.in),
# so no path of this machine is baked into the exported targets.
add_library(sensorplan_ompl INTERFACE)
target_include_directories(sensorplan_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(sensorplan_ompl INTERFACE ${OMPL_LIBRARIES})
file(GLOB SENSORPLAN_PLANNER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/planners/*.cpp)
add_library(sensorplan_planners ${SENSORPLAN_PLANNER_SOURCES})
target_link_libraries(sensorplan_planners PUBLIC sensorplan_core
  $<BUILD_INTERFACE:sensorplan_ompl> $<INSTALL_INTERFACE:sensorplan::ompl>
  Boost::serialization Boost::filesystem Boost::system)
set_target_properties(sensorplan_planners PROPERTIES EXPORT_NAME planners)
add_library(sensorplan::planners ALIAS sensorplan_planners)

# --- arm (sensorplan::arm): mesh loading (assimp), collision world (FCL), scene files (YAML), URDF
# arms (urdfdom, SRDF through tinyxml2), and the OMPL adapters that need FCL (src/planners:
# ArmValidityChecker, ArmMotionValidator, SceneSetup), on top of planners.
find_package(yaml-cpp REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(tinyxml2 REQUIRED)
include(cmake/sensorplanUrdfdom.cmake)
if(NOT sensorplan_urdfdom_FOUND)
  message(FATAL_ERROR "urdfdom not found by pkg-config (Debian: apt-get install liburdfdom-dev)")
endif()
file(GLOB_RECURSE SENSORPLAN_ARM_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/collision/*.cpp ${PROJECT_SOURCE_DIR}/src/scene/*.cpp
  ${PROJECT_SOURCE_DIR}/src/planners/*.cpp)
add_library(sensorplan_arm ${SENSORPLAN_ARM_SOURCES})
target_link_libraries(sensorplan_arm PUBLIC sensorplan_planners fcl nlohmann_json::nlohmann_json
  PRIVATE assimp::assimp yaml-cpp tinyxml2::tinyxml2 sensorplan::urdfdom)
set_target_properties(sensorplan_arm PROPERTIES EXPORT_NAME arm)
add_library(sensorplan::arm ALIAS sensorplan_arm)

# --- reactive (sensorplan::reactive): the ch. 3 reactive controller (subsumption layers, the simulated
# force sensor through FCL contacts, the cell-closing Plan layer) over a scene, on top of arm.
file(GLOB_RECURSE SENSORPLAN_REACTIVE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/reactive/*.cpp)
add_library(sensorplan_reactive ${SENSORPLAN_REACTIVE_SOURCES})
target_link_libraries(sensorplan_reactive PUBLIC sensorplan_arm)
set_target_properties(sensorplan_reactive PROPERTIES EXPORT_NAME reactive)
add_library(sensorplan::reactive ALIAS sensorplan_reactive)

# --- runs (not installed): one run as the CLI makes it, a grid run on a map file (io) or an arm run
# in a scene; the only layer below cli/ that sees io/.
file(GLOB SENSORPLAN_RUNS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/runs/*.cpp)
add_library(sensorplan_runs STATIC ${SENSORPLAN_RUNS_SOURCES})
target_link_libraries(sensorplan_runs PUBLIC sensorplan_arm)

# sensorplan::sensorplan: everything (planners, arm and reactive).
add_library(sensorplan INTERFACE)
target_link_libraries(sensorplan INTERFACE sensorplan_planners sensorplan_arm sensorplan_reactive)
add_library(sensorplan::sensorplan ALIAS sensorplan)

# --- pictures and plots (cairo: PNG and SVG) of graphs, explorations and numbers. Knows nothing of
# the experiments: eval uses viz, never the other way round.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
file(GLOB_RECURSE SENSORPLAN_VIZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/viz/*.cpp)
add_library(sensorplan_viz ${SENSORPLAN_VIZ_SOURCES})
target_link_libraries(sensorplan_viz PUBLIC sensorplan_core PRIVATE PkgConfig::CAIRO)

# --- the ch. 7 experiments behind `sensorplan reproduce`: random worlds, trials, the results table, and
# the figures' plots and pictures (through viz).
file(GLOB_RECURSE SENSORPLAN_EVAL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/eval/*.cpp)
add_library(sensorplan_eval ${SENSORPLAN_EVAL_SOURCES})
target_link_libraries(sensorplan_eval PUBLIC sensorplan_core sensorplan_viz PRIVATE Threads::Threads nlohmann_json::nlohmann_json)
# Shard documents carry the version: outcomes are merged only between runs of one version.
target_compile_definitions(sensorplan_eval PRIVATE SENSORPLAN_VERSION="${PROJECT_VERSION}")

# --- the command-line tool: every source but main.cpp in sensorplan_cli_lib, so that the fuzz target
# of the command line (tests/fuzz) links the same parser the tool runs.
file(GLOB SENSORPLAN_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
list(FILTER SENSORPLAN_CLI_SOURCES EXCLUDE REGEX "/main\\.cpp$")
if(SENSORPLAN_CLI_SOURCES)
  add_library(sensorplan_cli_lib STATIC ${SENSORPLAN_CLI_SOURCES})
  target_compile_definitions(sensorplan_cli_lib PRIVATE SENSORPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SENSORPLAN_VERSION="${PROJECT_VERSION}")
  target_link_libraries(sensorplan_cli_lib PUBLIC sensorplan::sensorplan sensorplan_runs sensorplan_viz sensorplan_eval
    nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
  # --viewer's page is src/cli/viewer.html, compiled in as one raw string (ViewerPage.cpp.in); editing
  # the page re-runs this configure step.
  set(SENSORPLAN_VIEWER_PAGE ${PROJECT_SOURCE_DIR}/src/cli/viewer.html)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SENSORPLAN_VIEWER_PAGE})
  file(READ ${SENSORPLAN_VIEWER_PAGE} SENSORPLAN_VIEWER_HTML)
  string(FIND "${SENSORPLAN_VIEWER_HTML}" ")sp_viewer_page" SENSORPLAN_VIEWER_DELIMITER_AT)
  if(NOT SENSORPLAN_VIEWER_DELIMITER_AT EQUAL -1)
    message(FATAL_ERROR "${SENSORPLAN_VIEWER_PAGE} contains \")sp_viewer_page\", the end of its raw string")
  endif()
  # The 3-D view of arm runs draws with three.js, Debian's libjs-three (a build dependency: the page
  # carries it inline, so that it opens from disk with nothing fetched).
  set(SENSORPLAN_THREE_JS_DIR /usr/share/javascript/three CACHE PATH
    "Folder of three.js (three.min.js, examples/js/controls/OrbitControls.js): Debian's libjs-three")
  foreach(part three.min.js examples/js/controls/OrbitControls.js)
    if(NOT EXISTS ${SENSORPLAN_THREE_JS_DIR}/${part})
      message(FATAL_ERROR "${SENSORPLAN_THREE_JS_DIR}/${part} not found: the viewer's 3-D view needs three.js; "
        "install it with `apt-get install -y libjs-three` (it is on the README's install line), or set "
        "SENSORPLAN_THREE_JS_DIR to a folder that holds ${part}")
    endif()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SENSORPLAN_THREE_JS_DIR}/${part})
  endforeach()
  file(READ ${SENSORPLAN_THREE_JS_DIR}/three.min.js SENSORPLAN_THREE_JS)
  file(READ ${SENSORPLAN_THREE_JS_DIR}/examples/js/controls/OrbitControls.js SENSORPLAN_ORBIT_CONTROLS_JS)
  # The page's own 3-D view, after the library (arm runs' pages only).
  set(SENSORPLAN_VIEWER3D_PAGE ${PROJECT_SOURCE_DIR}/src/cli/viewer3d.js)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SENSORPLAN_VIEWER3D_PAGE})
  file(READ ${SENSORPLAN_VIEWER3D_PAGE} SENSORPLAN_VIEWER3D_JS)
  string(REGEX MATCH "REVISION=\"([0-9a-z]+)\"" SENSORPLAN_THREE_REVISION_MATCH "${SENSORPLAN_THREE_JS}")
  set(SENSORPLAN_THREE_REVISION "${CMAKE_MATCH_1}")
  foreach(js SENSORPLAN_THREE_JS SENSORPLAN_ORBIT_CONTROLS_JS SENSORPLAN_VIEWER3D_JS)
    string(TOLOWER "${${js}}" SENSORPLAN_JS_LOWER)
    string(FIND "${SENSORPLAN_JS_LOWER}" "</script" SENSORPLAN_JS_SCRIPT_END_AT)
    string(FIND "${${js}}" ")sp_viewer_page" SENSORPLAN_JS_DELIMITER_AT)
    if(NOT SENSORPLAN_JS_SCRIPT_END_AT EQUAL -1 OR NOT SENSORPLAN_JS_DELIMITER_AT EQUAL -1)
      message(FATAL_ERROR "${SENSORPLAN_THREE_JS_DIR}: ${js} contains \"</script\" or \")sp_viewer_page\": "
        "it cannot be inlined into the viewer page")
    endif()
  endforeach()
  configure_file(${PROJECT_SOURCE_DIR}/src/cli/ViewerPage.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/ViewerPage.cpp
    @ONLY)
  target_sources(sensorplan_cli_lib PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/ViewerPage.cpp)
  target_include_directories(sensorplan_cli_lib PUBLIC ${PROJECT_SOURCE_DIR}/src/cli)

  add_executable(sensorplan_cli ${PROJECT_SOURCE_DIR}/src/cli/main.cpp)
  set_target_properties(sensorplan_cli PROPERTIES OUTPUT_NAME sensorplan)
  target_link_libraries(sensorplan_cli PRIVATE sensorplan_cli_lib)
endif()

# --- installation: headers, libraries, CLI and a CMake package (find_package(sensorplan)).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# Two export sets, so that a user without FCL, assimp or yaml-cpp can still load sensorplan::planners:
# sensorplanPlannersTargets.cmake (core, planners) and sensorplanArmTargets.cmake (arm, reactive, sensorplan),
# the latter loaded by the config file only when arm's dependencies are found.
install(TARGETS sensorplan_core sensorplan_planners EXPORT sensorplanPlannersTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS sensorplan_arm sensorplan_reactive sensorplan EXPORT sensorplanArmTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET sensorplan_cli)
  install(TARGETS sensorplan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY include/sensorplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  PATTERN "viz" EXCLUDE PATTERN "eval" EXCLUDE PATTERN "runs" EXCLUDE PATTERN "detail" EXCLUDE)
install(DIRECTORY environments/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sensorplan/environments)
set(SENSORPLAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sensorplan)
install(EXPORT sensorplanPlannersTargets NAMESPACE sensorplan:: DESTINATION ${SENSORPLAN_CMAKE_DIR})
install(EXPORT sensorplanArmTargets NAMESPACE sensorplan:: DESTINATION ${SENSORPLAN_CMAKE_DIR})
configure_package_config_file(cmake/sensorplanConfig.cmake.in ${CMAKE_BINARY_DIR}/sensorplanConfig.cmake
  INSTALL_DESTINATION ${SENSORPLAN_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/sensorplanConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/sensorplanConfig.cmake ${CMAKE_BINARY_DIR}/sensorplanConfigVersion.cmake
  cmake/sensorplanUrdfdom.cmake DESTINATION ${SENSORPLAN_CMAKE_DIR})

option(SENSORPLAN_BUILD_EXAMPLES "Build the example programs" ON)
if(SENSORPLAN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(SENSORPLAN_BUILD_TESTS OR SENSORPLAN_BUILD_FUZZERS)
  enable_testing()
endif()
if(SENSORPLAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SENSORPLAN_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(SENSORPLAN_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
