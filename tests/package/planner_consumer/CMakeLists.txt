# An application planning with stance through the installed CMake package: the
# problem built in code, progress followed, a search cancelled from another thread.
cmake_minimum_required(VERSION 3.22)
project(stance_planner_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(stance REQUIRED)
add_executable(planner_consumer main.cpp)
target_link_libraries(planner_consumer PRIVATE stance::formats)
