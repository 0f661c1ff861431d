# Small programs an OMPL user would copy. examples/downstream and examples/downstream_planners are
# separate projects too, built against an installed package (see tests/downstream.cmake).
add_executable(simple_setup_osp simple_setup_osp.cpp)
target_link_libraries(simple_setup_osp PRIVATE sensorplan::sensorplan)
add_executable(compare_planners compare_planners.cpp)
target_link_libraries(compare_planners PRIVATE sensorplan::sensorplan)
target_compile_definitions(compare_planners PRIVATE
  SENSORPLAN_EXAMPLE_SCENE="${PROJECT_SOURCE_DIR}/environments/2link-boxes.yaml")
# OSP and PDFS on a plain RealVector space: sensorplan::planners alone (no FCL, assimp, yaml-cpp).
add_executable(box_world downstream_planners/box_world.cpp)
target_link_libraries(box_world PRIVATE sensorplan::planners)
