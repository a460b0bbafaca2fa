# bench_kinematics: stance's kinematics next to MuJoCo 2.2.2 and KDL 1.5 (Debian packages).
# Debian's mujoco::mujoco imported target lists a non-existent include directory
# (/usr/include/libqhull_r/), which CMake rejects; use the library and header directly.
find_library(STANCE_MUJOCO_LIBRARY mujoco REQUIRED)
find_path(STANCE_MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
# Debian's kdl_parser ships a catkin-style config; its library and headers are plain.
find_library(STANCE_KDL_PARSER_LIBRARY kdl_parser REQUIRED)
find_path(STANCE_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)

stance_add_benchmark(kinematics
  SOURCES
    main.cpp
    bench_setup.cpp
    peer_check.cpp
    stance_bench.cpp
    mujoco_peer.cpp
    mujoco_bench.cpp
    kdl_peer.cpp
    kdl_bench.cpp
  DEPS
    stance::kinematics
    ${STANCE_MUJOCO_LIBRARY}
    ${orocos_kdl_LIBRARIES}
    ${STANCE_KDL_PARSER_LIBRARY}
    urdfdom::urdfdom_model)
target_include_directories(bench_kinematics SYSTEM PRIVATE
  ${STANCE_MUJOCO_INCLUDE_DIR} ${orocos_kdl_INCLUDE_DIRS} ${STANCE_KDL_PARSER_INCLUDE_DIR})
