# Small programs an OMPL user would copy. examples/downstream is a separate project (see tests/downstream.cmake).
add_executable(simple_setup_osp simple_setup_osp.cpp)
target_link_libraries(simple_setup_osp PRIVATE sensorplan::sensorplan)
add_executable(compare_planners compare_planners.cpp)
target_link_libraries(compare_planners PRIVATE sensorplan::sensorplan)
target_compile_definitions(compare_planners PRIVATE
  SENSORPLAN_EXAMPLE_SCENE="${PROJECT_SOURCE_DIR}/environments/2link-boxes.yaml")
