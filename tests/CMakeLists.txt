find_package(GTest REQUIRED)

# One test program per folder (tests mirror the source folders). Shared fixtures live in tests/common.
file(GLOB SENSORPLAN_TEST_COMMON CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
set(SENSORPLAN_TEST_DATA ${PROJECT_SOURCE_DIR}/environments)
file(GLOB SENSORPLAN_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SENSORPLAN_TEST_DIRS})
  get_filename_component(name ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR name STREQUAL "common")
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(NOT sources)
    continue()
  endif()
  add_executable(test_${name} ${sources} ${SENSORPLAN_TEST_COMMON})
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${name} PRIVATE sensorplan::sensorplan sensorplan_runs sensorplan_viz sensorplan_eval GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json)
  if(name STREQUAL "viz" OR name STREQUAL "cli")
    target_link_libraries(test_${name} PRIVATE PkgConfig::CAIRO)  # reads the pictures' (cli: the viewer's screenshots') pixels back
  endif()
  target_compile_definitions(test_${name} PRIVATE
    SENSORPLAN_DATA_DIR="${SENSORPLAN_TEST_DATA}"
    SENSORPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET sensorplan_cli)
    target_compile_definitions(test_${name} PRIVATE SENSORPLAN_CLI="$<TARGET_FILE:sensorplan_cli>")
    add_dependencies(test_${name} sensorplan_cli)
  endif()
  # One CTest test per GoogleTest suite, named after the suite (tests/discover_suites.cmake says
  # why), found after each link as gtest_discover_tests() does it; until the program is built its
  # place is held by a test test_NAME_NOT_BUILT that fails.
  set(suites_file ${CMAKE_CURRENT_BINARY_DIR}/test_${name}_suites.cmake)
  add_custom_command(TARGET test_${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:test_${name}> -DOUTPUT=${suites_file}
            -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR} -DTIMEOUT=600 -DDISCOVERY_TIMEOUT=60
            -P ${CMAKE_CURRENT_SOURCE_DIR}/discover_suites.cmake
    BYPRODUCTS ${suites_file}
    VERBATIM)
  set(include_file ${CMAKE_CURRENT_BINARY_DIR}/test_${name}_include.cmake)
  file(WRITE ${include_file}
    "if(EXISTS \"${suites_file}\")\n"
    "  include(\"${suites_file}\")\n"
    "else()\n"
    "  add_test(test_${name}_NOT_BUILT test_${name}_NOT_BUILT)\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include_file})
endforeach()

# The installed package works for projects outside this tree (tests/downstream.cmake). One install
# per ctest run (the fixture), then the projects, each declared by
#   sensorplan_downstream_test(NAME PROJECT examples/DIR [RUN "prog1;script.sh"] [CONFIGURE_ARGS ...] [NOT_LINKED ...]
#                              [ENVIRONMENT VAR=value ...])
# RUN names programs the project builds, or runner scripts in its folder (called with its build folder);
# ENVIRONMENT is set for that project's run (the runner scripts read their settings from it). Each
# declaration writes a job file; one test, downstream_projects, runs all jobs at once
# (tests/downstream_all.cmake): each project is a configure, a build of one to three programs and a
# run, mostly single-threaded compiles, so run one after another they left a core idle for 20 s.
set(SENSORPLAN_DOWNSTREAM_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/downstream.cmake)
# The projects build with CMAKE_BUILD_TYPE=None, as Debian's packaging does (no optimisation flags):
# a third less compile time than Release for the same check.
set(SENSORPLAN_DOWNSTREAM_ARGS -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_TYPE=None)
add_test(NAME downstream_install
  COMMAND ${CMAKE_COMMAND} ${SENSORPLAN_DOWNSTREAM_ARGS} -DMODE=install -P ${SENSORPLAN_DOWNSTREAM_SCRIPT})
set_tests_properties(downstream_install PROPERTIES FIXTURES_SETUP sensorplan_installed TIMEOUT 300)

set(SENSORPLAN_DOWNSTREAM_JOBS "")
function(sensorplan_downstream_test name)
  cmake_parse_arguments(D "" "PROJECT" "RUN;CONFIGURE_ARGS;NOT_LINKED;ENVIRONMENT" ${ARGN})
  set(job ${CMAKE_BINARY_DIR}/downstream/jobs/${name}.cmake)
  set(text "# Written by tests/CMakeLists.txt: the downstream project ${name} (read by tests/downstream.cmake).\n")
  foreach(var PROJECT RUN CONFIGURE_ARGS NOT_LINKED)
    string(APPEND text "set(${var} [==[${D_${var}}]==])\n")
  endforeach()
  foreach(assignment IN LISTS D_ENVIRONMENT)
    string(FIND "${assignment}" "=" at)
    string(SUBSTRING "${assignment}" 0 ${at} key)
    math(EXPR from "${at} + 1")
    string(SUBSTRING "${assignment}" ${from} -1 value)
    string(APPEND text "set(ENV{${key}} [==[${value}]==])\n")
  endforeach()
  file(WRITE ${job} "${text}")
  set(SENSORPLAN_DOWNSTREAM_JOBS ${SENSORPLAN_DOWNSTREAM_JOBS} ${job} PARENT_SCOPE)
endfunction()

# examples/downstream: everything (sensorplan::sensorplan), example (a) built against the package.
sensorplan_downstream_test(downstream_package PROJECT examples/downstream RUN downstream)
# examples/downstream_planners: only sensorplan::planners, on a machine that (as far as
# find_package can tell) has no FCL, assimp or yaml-cpp; the program must not link them, nor the
# URDF parser (urdfdom, tinyxml2).
sensorplan_downstream_test(downstream_planners PROJECT examples/downstream_planners RUN box_world
  CONFIGURE_ARGS -DCMAKE_DISABLE_FIND_PACKAGE_fcl=ON -DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON
                 -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON -DSENSORPLAN_EXPECT_NO_ARM=ON
  NOT_LINKED fcl assimp yaml-cpp urdfdom tinyxml)
# examples/ompl_user: what an outside OMPL user writes (OMPL's KinematicChain and Point2D demos with
# OSP/PDFS added, every kind of space with path and PlannerData checks), on sensorplan::planners only.
# The chain runs twice per size (OSP and PDFS are deterministic; RRTConnect's two runs differ) with a
# 0.1 s limit at 7 and 10 links instead of run_all.sh's 1 s: this test checks that every claim is
# valid and that a planner stops at its limit, not how far it gets in a second (that is the
# benchmarks' job, docs/PERFORMANCE.md). 3 and 5 links still keep 10 s and are solved by all three
# planners; at 7 and 10 links RRTConnect's solutions are checked and OSP and PDFS time out, as most
# of them do at 1 s too; the 3 s they spent timing out there are saved.
sensorplan_downstream_test(downstream_ompl_user PROJECT examples/ompl_user RUN run_all.sh
  NOT_LINKED fcl assimp yaml-cpp
  ENVIRONMENT "OMPL_USER_CHAIN_ARGS=2 10 0.1")
# The config file's components (COMPONENTS planners / arm: MODE=components of downstream.cmake), a
# job of its own beside the projects.
set(components_job ${CMAKE_BINARY_DIR}/downstream/jobs/downstream_components.cmake)
file(WRITE ${components_job}
  "# Written by tests/CMakeLists.txt: the config file's components (read by tests/downstream.cmake).\nset(MODE components)\n")
list(APPEND SENSORPLAN_DOWNSTREAM_JOBS ${components_job})
# All of them at once; its output (ctest --output-on-failure) names each job that failed and shows
# its log.
string(REPLACE ";" "," jobs "${SENSORPLAN_DOWNSTREAM_JOBS}")
add_test(NAME downstream_projects
  COMMAND ${CMAKE_COMMAND} ${SENSORPLAN_DOWNSTREAM_ARGS} -DSCRIPT=${SENSORPLAN_DOWNSTREAM_SCRIPT} "-DJOBS=${jobs}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream_all.cmake)
set_tests_properties(downstream_projects PROPERTIES FIXTURES_REQUIRED sensorplan_installed TIMEOUT 900 PROCESSORS 2)

# The folder dependency graph (from #include lines) is acyclic and as docs/ARCHITECTURE.md draws it.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME folder_dependencies COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/folder_deps.py --check)
endif()

# Sweeps past one machine (docs/CLUSTERS.md): a real single-node Slurm runs examples/slurm's array
# and merge jobs, and the merged results must equal one unsharded run. Skipped (exit 77, with the
# reason) where Slurm cannot start: not root, slurm-wlm or munge not installed.
if(TARGET sensorplan_cli)
  add_test(NAME slurm_sweeps
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:sensorplan_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_sweeps PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
endif()

# Planner Arena (Debian's ompl-plannerarena) on a `benchmark` database, checked in headless chromium
# (tests/plannerarena/plannerarena_check.py, docs/BENCHMARKS.md). Skipped (exit 77, with the reason)
# where ompl-plannerarena (or SENSORPLAN_PLANNERARENA_DIR, a copy of its app), R's Debian packages for
# it or chromium are not installed; R's `pool`, which Debian lacks, it installs from plannerarena/vendor.
if(TARGET sensorplan_cli AND Python3_Interpreter_FOUND)
  add_test(NAME plannerarena
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plannerarena/plannerarena_check.py
            $<TARGET_FILE:sensorplan_cli> ${CMAKE_CURRENT_BINARY_DIR}/plannerarena-scratch)
  set_tests_properties(plannerarena PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
