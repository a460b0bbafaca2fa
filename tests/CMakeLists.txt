find_package(GTest REQUIRED)
include(GoogleTest)

# Counting allocator and shared test helpers.
add_library(stance_test_support STATIC support/allocation_counter.cpp)
target_include_directories(stance_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(stance_test_support PUBLIC GTest::gtest)
stance_target_options(stance_test_support)

# stance_add_test(NAME LABEL <module> SOURCES ... DEPS ...)
# One GoogleTest executable; every test in it is registered with CTest under LABEL.
function(stance_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} stance_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE STANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  stance_target_options(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(module IN LISTS STANCE_BUILT_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(app)

# find_package(stance) works after cmake --install (a robot's software links the libraries).
add_test(NAME Package.InstallAndFindPackage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/install_and_consume.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Package.InstallAndFindPackage PROPERTIES LABELS "kinematics;planner" TIMEOUT 600
                     PASS_REGULAR_EXPRESSION "both consumers built and ran")

# The API reference (docs/Doxyfile) builds from the public headers without a warning.
if(STANCE_DOXYGEN)
  add_test(NAME Docs.DoxygenWithoutWarnings
           COMMAND ${CMAKE_COMMAND} -E env STANCE_DOXYGEN_OUTPUT=${PROJECT_BINARY_DIR}/doxygen-test
                   ${STANCE_DOXYGEN} docs/Doxyfile
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Docs.DoxygenWithoutWarnings PROPERTIES LABELS docs TIMEOUT 300)
else()
  message(STATUS "doxygen not found: the API reference is not checked (scripts/install-deps.sh installs it)")
endif()
