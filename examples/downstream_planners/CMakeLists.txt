# A downstream project that needs only sensorplan::planners (OMPL, Eigen, Boost): it configures,
# builds and runs on a machine without FCL, assimp or yaml-cpp.
#   cmake -S examples/downstream_planners -B build-dp -DCMAKE_PREFIX_PATH=<install prefix>
# tests/downstream.cmake configures it with CMAKE_DISABLE_FIND_PACKAGE_{fcl,assimp,yaml-cpp}=ON
# and SENSORPLAN_EXPECT_NO_ARM=ON, then checks with ldd that the program links none of them.
cmake_minimum_required(VERSION 3.16)
project(sensorplan_downstream_planners LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(sensorplan 0.1 REQUIRED)
option(SENSORPLAN_EXPECT_NO_ARM "Fail unless sensorplan::arm was left out (its dependencies hidden)" OFF)
if(SENSORPLAN_EXPECT_NO_ARM AND (TARGET sensorplan::arm OR fcl_FOUND OR assimp_FOUND OR yaml-cpp_FOUND))
  message(FATAL_ERROR "FCL, assimp or yaml-cpp was found although hidden: the check would prove nothing")
endif()
add_executable(box_world box_world.cpp)
target_link_libraries(box_world PRIVATE sensorplan::planners)
