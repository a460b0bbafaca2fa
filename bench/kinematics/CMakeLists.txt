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

# bench_kinematics_v3: stance's own timings again, its kinematics built for x86-64-v3
# (AVX2 + FMA), so that the portable default (STANCE_ARCH empty) is measured against
# the fast build on the same machine, one run after the other
# (docs/benchmarks.md, "CPU targets"). Built where the default is not already v3.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT STANCE_ARCH STREQUAL "x86-64-v3"
   AND NOT STANCE_SANITIZE AND NOT STANCE_SANITIZE_THREAD)
  get_target_property(kinematics_sources stance_kinematics SOURCES)
  list(TRANSFORM kinematics_sources PREPEND ${PROJECT_SOURCE_DIR}/kinematics/)
  add_library(bench_kinematics_v3_library STATIC ${kinematics_sources})
  target_include_directories(bench_kinematics_v3_library PUBLIC ${PROJECT_SOURCE_DIR}/kinematics/include)
  target_link_libraries(bench_kinematics_v3_library PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
  target_compile_options(bench_kinematics_v3_library PUBLIC -march=x86-64-v3)
  target_compile_features(bench_kinematics_v3_library PUBLIC cxx_std_20)
  add_executable(bench_kinematics_v3 stance_bench.cpp bench_setup.cpp)
  target_link_libraries(bench_kinematics_v3 PRIVATE bench_kinematics_v3_library benchmark::benchmark_main)
  target_compile_definitions(bench_kinematics_v3 PRIVATE STANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         STANCE_BENCH_NAME="stance-x86-64-v3")
  set_target_properties(bench_kinematics_v3 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
