find_package(benchmark REQUIRED)

# stance_add_benchmark(<module> SOURCES ... DEPS ...) builds bench/bench_<module>.
function(stance_add_benchmark module)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  set(target bench_${module})
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${target} PRIVATE STANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  stance_target_options(${target})
endfunction()

foreach(module IN LISTS STANCE_BUILT_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# The posture generator's benchmark (label `posture`, built with the planner).
if(TARGET stance_planner)
  add_subdirectory(posture)
  add_subdirectory(motion)
endif()
