# Cross-building stance for arm64 (aarch64) Linux with Debian's cross compiler
# (crossbuild-essential-arm64) against a sysroot of Debian's arm64 packages, and
# running what it builds (tests, gtest discovery) under qemu-user-static.
# scripts/cross-arm64.sh makes the sysroot and uses this file; STANCE_ARM64_SYSROOT
# names the sysroot.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

if(NOT DEFINED ENV{STANCE_ARM64_SYSROOT})
  message(FATAL_ERROR "aarch64 toolchain: set STANCE_ARM64_SYSROOT to the arm64 sysroot "
                      "(scripts/cross-arm64.sh makes one)")
endif()
set(CMAKE_SYSROOT $ENV{STANCE_ARM64_SYSROOT})
# Libraries, headers and CMake packages from the sysroot only; programs from the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# BLAS and LAPACK are Debian alternatives: their libraries live in subfolders.
set(CMAKE_BUILD_RPATH ${CMAKE_SYSROOT}/usr/lib/aarch64-linux-gnu/blas ${CMAKE_SYSROOT}/usr/lib/aarch64-linux-gnu/lapack)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64-static -L ${CMAKE_SYSROOT})
