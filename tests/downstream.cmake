# CTest script: sensorplan as a project outside this tree sees it, after `cmake --install`.
#
#   cmake -DBUILD_DIR=<this build> -DSOURCE_DIR=<this source> [options] -P downstream.cmake
#
# MODE=install     install BUILD_DIR into PREFIX, nothing else (the fixture the other modes share).
# MODE=project     (default) configure, build and run PROJECT against PREFIX (installing first if
#                  PREFIX has no package yet, so the script also works on its own):
#   PROJECT        the project's folder, relative to SOURCE_DIR (default examples/downstream)
#   RUN            what to run afterwards, a list ("a;b" or "a,b"): a program the project built
#                  (found in its build folder), or a file of the project's folder (a runner
#                  script, executable), run as `<file> <project build folder>` in that folder.
#                  Default: the project folder's name.
#   CONFIGURE_ARGS extra arguments for the project's configure step (a list, "," also separates).
#   BUILD_TYPE     the project's CMAKE_BUILD_TYPE (default Release, what a user builds; the test
#                  suite passes None, Debian's packaging type: no optimisation flags compile the
#                  OMPL-heavy programs a third faster, and what these tests check, that the package
#                  works from outside, does not depend on it).
#   NOT_LINKED     library names (e.g. "fcl;assimp;yaml-cpp") that must appear neither in `ldd` of
#                  any program the project built (the executables at the top of its build folder),
#                  nor in its link command lines, nor in the installed sensorplanPlannersTargets*.cmake.
# MODE=components  the config file's components: COMPONENTS planners never looks for FCL, assimp
#                  or yaml-cpp; COMPONENTS arm with fcl hidden fails saying so.
# PREFIX           the install prefix (default BUILD_DIR/downstream-prefix).
# BUILD_JOBS       parallel jobs of the project's build (default 4).
# JOB           a file of set() lines for PROJECT, RUN, CONFIGURE_ARGS, NOT_LINKED (and ENV{...}),
#                as tests/CMakeLists.txt writes them for downstream_all.cmake; read before the rest.
if(JOB)
  include(${JOB})
endif()
if(NOT BUILD_DIR OR NOT SOURCE_DIR)
  message(FATAL_ERROR "downstream.cmake needs -DBUILD_DIR=... and -DSOURCE_DIR=...")
endif()
if(NOT PREFIX)
  set(PREFIX ${BUILD_DIR}/downstream-prefix)
endif()
if(NOT MODE)
  set(MODE project)
endif()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()
foreach(var RUN CONFIGURE_ARGS NOT_LINKED)
  string(REPLACE "," ";" ${var} "${${var}}")
endforeach()

# Runs one command; fails the test with its output unless it exits 0 (or, with EXPECT_FAIL, unless
# it fails). Its output is left in step_out.
function(step)
  cmake_parse_arguments(S "EXPECT_FAIL" "WORKING_DIRECTORY" "COMMAND" ${ARGN})
  if(NOT S_WORKING_DIRECTORY)
    set(S_WORKING_DIRECTORY ${BUILD_DIR})
  endif()
  string(REPLACE ";" " " shown "${S_COMMAND}")
  message("-- ${shown}")
  execute_process(COMMAND ${S_COMMAND} WORKING_DIRECTORY ${S_WORKING_DIRECTORY}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(step_out "${out}${err}" PARENT_SCOPE)
  if(S_EXPECT_FAIL)
    if(rc EQUAL 0)
      message(FATAL_ERROR "expected to fail but succeeded: ${shown}\n${out}${err}")
    endif()
  else()
    message("${out}")
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "downstream step failed (${rc}): ${shown}\n${out}\n${err}")
    endif()
  endif()
endfunction()

function(install_package)
  file(REMOVE_RECURSE ${PREFIX})
  step(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})
endfunction()

if(MODE STREQUAL "install")
  install_package()
  return()
endif()
file(GLOB_RECURSE installed_config ${PREFIX}/*/sensorplanConfig.cmake)
if(NOT installed_config)
  install_package()
endif()

if(MODE STREQUAL "components")
  set(probe ${BUILD_DIR}/downstream/components-probe)
  foreach(case planners arm)
    file(REMOVE_RECURSE ${probe}/${case})
    file(MAKE_DIRECTORY ${probe}/${case}/src)
  endforeach()
  # COMPONENTS planners: FCL is installed here, yet never searched (fcl_DIR stays unset).
  file(WRITE ${probe}/planners/src/CMakeLists.txt [=[
cmake_minimum_required(VERSION 3.16)
project(probe_planners LANGUAGES CXX)
find_package(sensorplan REQUIRED COMPONENTS planners)
foreach(t sensorplan::planners sensorplan::core)
  if(NOT TARGET ${t})
    message(FATAL_ERROR "${t} missing")
  endif()
endforeach()
if(TARGET sensorplan::arm OR DEFINED fcl_DIR OR DEFINED assimp_DIR OR DEFINED yaml-cpp_DIR)
  message(FATAL_ERROR "COMPONENTS planners looked for FCL, assimp or yaml-cpp")
endif()
]=])
  step(COMMAND ${CMAKE_COMMAND} -S ${probe}/planners/src -B ${probe}/planners/build -DCMAKE_PREFIX_PATH=${PREFIX})
  # COMPONENTS arm with fcl hidden: fails, naming what is missing.
  file(WRITE ${probe}/arm/src/CMakeLists.txt [=[
cmake_minimum_required(VERSION 3.16)
project(probe_arm LANGUAGES CXX)
find_package(sensorplan REQUIRED COMPONENTS arm)
]=])
  step(EXPECT_FAIL COMMAND ${CMAKE_COMMAND} -S ${probe}/arm/src -B ${probe}/arm/build -DCMAKE_PREFIX_PATH=${PREFIX}
    -DCMAKE_DISABLE_FIND_PACKAGE_fcl=ON)
  if(NOT step_out MATCHES "sensorplan::arm not available: fcl not found")
    message(FATAL_ERROR "COMPONENTS arm without fcl failed, but without saying why:\n${step_out}")
  endif()
  message("COMPONENTS arm without fcl fails with: sensorplan::arm not available: fcl not found")
  return()
endif()

if(NOT MODE STREQUAL "project")
  message(FATAL_ERROR "MODE=${MODE}: expected install, project or components")
endif()
if(NOT PROJECT)
  set(PROJECT examples/downstream)
endif()
get_filename_component(name ${PROJECT} NAME)
if(NOT RUN)
  set(RUN ${name})
endif()
set(project_dir ${SOURCE_DIR}/${PROJECT})
set(build ${BUILD_DIR}/downstream/${name}-build)
file(REMOVE_RECURSE ${build})

step(COMMAND ${CMAKE_COMMAND} -S ${project_dir} -B ${build} -DCMAKE_PREFIX_PATH=${PREFIX}
  -DCMAKE_BUILD_TYPE=${BUILD_TYPE} ${CONFIGURE_ARGS})
# Every program of the project compiled at once (-j4: ompl_user has three). With -j2 its third
# program waited for one of the first two and then compiled alone at the end of
# downstream_projects, while the other projects were done and a core stood idle.
if(NOT BUILD_JOBS)
  set(BUILD_JOBS 4)
endif()
step(COMMAND ${CMAKE_COMMAND} --build ${build} -j${BUILD_JOBS})

# Run: a program of the build folder, or a runner script of the project's folder.
foreach(r IN LISTS RUN)
  if(EXISTS ${build}/${r} AND NOT IS_DIRECTORY ${build}/${r})
    step(COMMAND ${build}/${r} WORKING_DIRECTORY ${build})
  elseif(EXISTS ${project_dir}/${r} AND NOT IS_DIRECTORY ${project_dir}/${r})
    step(COMMAND ${project_dir}/${r} ${build} WORKING_DIRECTORY ${build})
  else()
    message(FATAL_ERROR "RUN entry '${r}' is neither a program in ${build} nor a file in ${project_dir}")
  endif()
endforeach()

if(NOT_LINKED)
  # Every program the project built (the ELF files at the top of its build folder).
  set(programs "")
  file(GLOB candidates ${build}/*)
  foreach(f IN LISTS candidates)
    if(NOT IS_DIRECTORY ${f})
      file(READ ${f} magic LIMIT 4 HEX)
      if(magic STREQUAL "7f454c46")
        list(APPEND programs ${f})
      endif()
    endif()
  endforeach()
  if(NOT programs)
    message(FATAL_ERROR "NOT_LINKED: no program found in ${build}")
  endif()
  file(GLOB planner_targets ${PREFIX}/*/cmake/sensorplan/sensorplanPlannersTargets*.cmake
    ${PREFIX}/*/*/cmake/sensorplan/sensorplanPlannersTargets*.cmake)
  if(NOT planner_targets)
    message(FATAL_ERROR "no sensorplanPlannersTargets*.cmake under ${PREFIX}")
  endif()
  file(GLOB_RECURSE link_lines ${build}/CMakeFiles/*/link.txt)
  foreach(lib IN LISTS NOT_LINKED)
    foreach(f IN LISTS planner_targets link_lines)
      file(READ ${f} text)
      if(text MATCHES "(^|[^A-Za-z0-9_])(lib)?${lib}([^A-Za-z0-9_]|$)")
        message(FATAL_ERROR "${f} mentions ${lib}:\n${text}")
      endif()
    endforeach()
    foreach(p IN LISTS programs)
      execute_process(COMMAND ldd ${p} RESULT_VARIABLE rc OUTPUT_VARIABLE deps ERROR_VARIABLE err)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "ldd ${p} failed (${rc}): ${err}")
      endif()
      string(FIND "${deps}" "lib${lib}.so" at)
      if(NOT at EQUAL -1)
        message(FATAL_ERROR "${p} links lib${lib}:\n${deps}")
      endif()
    endforeach()
  endforeach()
  foreach(p IN LISTS programs)
    message("ldd ${p}: none of ${NOT_LINKED}")
  endforeach()
endif()
