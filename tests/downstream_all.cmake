# CTest script: several downstream projects at once, each one `cmake -DJOB=FILE -P downstream.cmake`
# (tests/CMakeLists.txt writes the job files), its output in FILE.log. Fails naming every project
# that failed, with its log; prints every log either way.
#
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DBUILD_TYPE=... -DSCRIPT=downstream.cmake -DJOBS=a.cmake,b.cmake
#         -P downstream_all.cmake
foreach(var BUILD_DIR SOURCE_DIR SCRIPT JOBS)
  if(NOT ${var})
    message(FATAL_ERROR "downstream_all.cmake needs -D${var}=...")
  endif()
endforeach()
string(REPLACE "," ";" JOBS "${JOBS}")
# execute_process runs its COMMANDs concurrently (as a pipeline); each writes only to its log, so
# nothing flows through the pipes.
set(pipeline "")
foreach(job IN LISTS JOBS)
  list(APPEND pipeline COMMAND sh -c "exec \"$0\" \"$@\" > \"${job}.log\" 2>&1" ${CMAKE_COMMAND}
       -DBUILD_DIR=${BUILD_DIR} -DSOURCE_DIR=${SOURCE_DIR} -DBUILD_TYPE=${BUILD_TYPE} -DJOB=${job} -P ${SCRIPT})
endforeach()
execute_process(${pipeline} RESULTS_VARIABLE codes)
set(failed "")
foreach(job IN LISTS JOBS)
  list(FIND JOBS "${job}" i)
  list(GET codes ${i} code)
  get_filename_component(name "${job}" NAME_WE)
  file(READ "${job}.log" log)
  message("===== ${name} (exit ${code}) =====\n${log}")
  if(NOT code EQUAL 0)
    list(APPEND failed ${name})
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "downstream projects failed: ${failed} (their logs are above)")
endif()
message("downstream projects passed: ${JOBS}")
