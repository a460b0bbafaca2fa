cmake_minimum_required(VERSION 3.22)
project(stance VERSION 0.1.0 LANGUAGES CXX)

# Release by default: stance is used for timing, and its tests are fast in Release.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# What is built beyond the planning libraries and the `stance` command. Off by
# default, the parts whose dependencies planning does not need: the viewer (Node.js
# and npm bundle three.js into it at build time), the physics check (MuJoCo), and
# the benchmarks (each measures stance beside its peers: KDL, MuJoCo, FCL, IPOPT,
# NLopt). scripts/test.sh turns every part on.
option(STANCE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(STANCE_BUILD_BENCHMARKS "Build the Google Benchmark programs and their peers" OFF)
option(STANCE_BUILD_VIEWER "Build the plan viewer: stance view, stance figures, stance export (needs Node.js, npm)" OFF)
option(STANCE_BUILD_PHYSICS "Build the physics check: stance simulate (needs MuJoCo)" OFF)
option(STANCE_BUILD_PYTHON "Build the Python module stance (needs pybind11, python3-dev)" OFF)
option(STANCE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STANCE_SANITIZE_THREAD "Build with ThreadSanitizer (not with STANCE_SANITIZE)" OFF)
if(STANCE_SANITIZE AND STANCE_SANITIZE_THREAD)
  message(FATAL_ERROR "STANCE_SANITIZE and STANCE_SANITIZE_THREAD cannot be combined")
endif()
option(STANCE_BUILD_FUZZERS "Build the libFuzzer targets of the readers (clang; implies the sanitizers)" OFF)
if(STANCE_BUILD_FUZZERS)
  set(STANCE_SANITIZE ON CACHE BOOL "" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for the fuzzer, in every library
endif()
# Target CPU (-march). Empty, the default, leaves the compiler's: on Debian's amd64
# the x86-64 baseline (SSE2), which runs on any x86-64 computer, however old or
# embedded, and on arm64 the ARMv8-A baseline. x86-64-v3 (AVX2 + FMA, about 2013
# on) is the fast build, measured against the baseline by bench_kinematics;
# "native" tunes for the build machine. A search may take another path on another
# target (FMA rounds differently); on each it is deterministic.
set(STANCE_ARCH "" CACHE STRING "Value for -march (empty: the compiler's default; x86-64-v3: the fast build)")
option(STANCE_WERROR "Treat warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(StanceModule)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# One library per module folder, in dependency order; a folder that does not
# exist yet is skipped so the tree builds at every stage of the project.
set(STANCE_MODULES kinematics collision sqp planner formats)
if(STANCE_BUILD_VIEWER)
  list(APPEND STANCE_MODULES viewer)
endif()
if(STANCE_BUILD_PHYSICS)
  list(APPEND STANCE_MODULES physics)
endif()
set(STANCE_BUILT_MODULES "")
foreach(module IN LISTS STANCE_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
    list(APPEND STANCE_BUILT_MODULES ${module})
  endif()
endforeach()

# Tools of the stance program beside app/, not installed as libraries.
if(STANCE_BUILD_VIEWER)
  add_subdirectory(tools/figures)
endif()
add_subdirectory(app)

# `cmake --build build --target doc`: the API reference in build/doxygen/html.
find_program(STANCE_DOXYGEN doxygen)
if(STANCE_DOXYGEN)
  add_custom_target(doc
                    COMMAND ${CMAKE_COMMAND} -E env STANCE_DOXYGEN_OUTPUT=${PROJECT_BINARY_DIR}/doxygen
                            ${STANCE_DOXYGEN} docs/Doxyfile
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    COMMENT "The API reference in ${PROJECT_BINARY_DIR}/doxygen/html")
endif()

if(STANCE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STANCE_BUILD_PYTHON)
  add_subdirectory(python)  # its tests too
endif()
if(STANCE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(STANCE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

stance_install_package()
