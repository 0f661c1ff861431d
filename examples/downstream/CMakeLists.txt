# A downstream project: builds against an installed sensorplan.
#   cmake -S examples/downstream -B build-downstream -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.16)
project(sensorplan_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(sensorplan 0.1 REQUIRED)
# The program is example (a), examples/simple_setup_osp.cpp.
add_executable(downstream ${CMAKE_CURRENT_SOURCE_DIR}/../simple_setup_osp.cpp)
target_link_libraries(downstream PRIVATE sensorplan::sensorplan)
