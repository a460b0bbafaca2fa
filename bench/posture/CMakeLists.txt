# bench_posture: the posture catalogue (tests/planner/posture_catalogue.hpp) from
# perturbed starts, solved by the posture generator (stance SQP) and, through the
# same PostureProblem, by IPOPT and NLopt SLSQP (adapters of bench/sqp, by path).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt 2.7 REQUIRED CONFIG)

set(SQP_BENCH_DIR ${PROJECT_SOURCE_DIR}/bench/sqp)
stance_add_benchmark(posture
  SOURCES
    posture_bench.cpp
    posture_instances.cpp
    ${SQP_BENCH_DIR}/evaluation_cache.cpp
    ${SQP_BENCH_DIR}/ipopt_adapter.cpp
    ${SQP_BENCH_DIR}/nlopt_slsqp_adapter.cpp
  DEPS stance::formats PkgConfig::IPOPT NLopt::nlopt)
target_include_directories(bench_posture PRIVATE ${SQP_BENCH_DIR} ${PROJECT_SOURCE_DIR}/tests/planner
                                                 ${PROJECT_SOURCE_DIR}/planner/src)
