# libFuzzer targets for the readers (-DSTANCE_BUILD_FUZZERS=ON with clang, which also
# builds the libraries with AddressSanitizer, UndefinedBehaviorSanitizer and coverage
# instrumentation). scripts/fuzz.sh runs each for a bounded time on the corpus in
# fuzz/corpus/<target>.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "STANCE_BUILD_FUZZERS needs clang (CXX=clang++-15, Debian's clang-15 and libfuzzer-15-dev)")
endif()
function(stance_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE STANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  stance_target_options(${name})
endfunction()
stance_add_fuzzer(fuzz_urdf DEPS stance::kinematics)
stance_add_fuzzer(fuzz_sidecar DEPS stance::formats)
stance_add_fuzzer(fuzz_scenario DEPS stance::formats)
stance_add_fuzzer(fuzz_plan_file DEPS stance::formats)
stance_add_fuzzer(fuzz_distance DEPS stance::collision)
stance_add_fuzzer(fuzz_qp DEPS stance::sqp)
stance_add_fuzzer(fuzz_sqp DEPS stance::sqp)
