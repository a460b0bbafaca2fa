# A robot's own software linking stance through the installed CMake package.
cmake_minimum_required(VERSION 3.22)
project(stance_consumer LANGUAGES CXX)
find_package(stance REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE stance::kinematics)
