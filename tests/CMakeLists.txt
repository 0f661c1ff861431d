find_package(GTest REQUIRED)
include(GoogleTest)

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
  target_link_libraries(test_${name} PRIVATE sensorplan::sensorplan sensorplan_viz GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json)
  target_compile_definitions(test_${name} PRIVATE
    SENSORPLAN_DATA_DIR="${SENSORPLAN_TEST_DATA}"
    SENSORPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET sensorplan_cli)
    target_compile_definitions(test_${name} PRIVATE SENSORPLAN_CLI="$<TARGET_FILE:sensorplan_cli>")
    add_dependencies(test_${name} sensorplan_cli)
  endif()
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The installed package works for a project outside this tree (examples/downstream).
add_test(NAME downstream_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream.cmake)
set_tests_properties(downstream_package PROPERTIES TIMEOUT 900)
