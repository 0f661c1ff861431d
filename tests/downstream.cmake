# CTest script: install this build into a private prefix, then configure, build and run the
# downstream example (examples/downstream) against it, as an OMPL app author would.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -P downstream.cmake
set(prefix ${BUILD_DIR}/downstream-prefix)
set(build ${BUILD_DIR}/downstream-build)
file(REMOVE_RECURSE ${prefix} ${build})
foreach(step
    "${CMAKE_COMMAND};--install;${BUILD_DIR};--prefix;${prefix}"
    "${CMAKE_COMMAND};-S;${SOURCE_DIR}/examples/downstream;-B;${build};-DCMAKE_PREFIX_PATH=${prefix};-DCMAKE_BUILD_TYPE=Release"
    "${CMAKE_COMMAND};--build;${build};-j2"
    "${build}/downstream")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "downstream step failed (${rc}): ${step}\n${err}")
  endif()
endforeach()
