# One Google Benchmark program per bench/*.cpp. Speed is measured here, never in the tests.
file(GLOB SENSORPLAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${SENSORPLAN_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sensorplan::sensorplan benchmark::benchmark)
endforeach()
