# Helpers shared by every module's CMakeLists.txt.

# Compile options every stance target gets.
function(stance_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(STANCE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(STANCE_ARCH AND NOT STANCE_SANITIZE AND NOT STANCE_SANITIZE_THREAD)
    target_compile_options(${target} PRIVATE -march=${STANCE_ARCH})
  endif()
  if(STANCE_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(STANCE_SANITIZE_THREAD)
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  endif()
endfunction()

# stance_add_module(NAME SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Builds library stance_<NAME> (alias stance::<NAME>) from <NAME>/src, with public
# headers in <NAME>/include, and registers it for installation and export.
function(stance_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target stance_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(stance::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME stance_${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  # The public headers use C++20 (std::stop_token, <numbers>): consumers get it too.
  target_compile_features(${target} PUBLIC cxx_std_20)
  stance_target_options(${target})
  # Eigen's alignment of fixed-size members depends on the instruction set, so code
  # that includes stance headers must be compiled for the same target CPU.
  if(STANCE_ARCH AND NOT STANCE_SANITIZE AND NOT STANCE_SANITIZE_THREAD)
    target_compile_options(${target} PUBLIC -march=${STANCE_ARCH})
  endif()
  # Sanitizer flags must reach consumers too, or ASan reports false container overflows.
  if(STANCE_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
  if(STANCE_SANITIZE_THREAD)
    target_compile_options(${target} PUBLIC -fsanitize=thread)
    target_link_options(${target} PUBLIC -fsanitize=thread)
  endif()
  install(TARGETS ${target} EXPORT stanceTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # include/stance/<module>/detail holds what other stance modules share but users
  # do not see (the YAML reader): not installed.
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          PATTERN detail EXCLUDE)
endfunction()

# Writes and installs stanceConfig.cmake so that find_package(stance) works.
function(stance_install_package)
  include(CMakePackageConfigHelpers)
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/stance)
  install(EXPORT stanceTargets NAMESPACE stance:: DESTINATION ${config_dir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/stanceConfig.cmake.in
    ${PROJECT_BINARY_DIR}/stanceConfig.cmake INSTALL_DESTINATION ${config_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/stanceConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/stanceConfig.cmake
                ${PROJECT_BINARY_DIR}/stanceConfigVersion.cmake
          DESTINATION ${config_dir})
  file(GLOB find_modules ${PROJECT_SOURCE_DIR}/cmake/Find*.cmake)
  install(FILES ${find_modules} DESTINATION ${config_dir})
endfunction()
