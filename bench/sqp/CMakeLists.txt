# bench_sqp: the Hock-Schittkowski set solved by stance, IPOPT and NLopt SLSQP, and QP36.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt 2.7 REQUIRED CONFIG)

# The HS transcriptions live with the sqp tests; compile them here by path so that
# neither side owns a library target of the other.
set(HS_DIR ${PROJECT_SOURCE_DIR}/tests/sqp)
stance_add_benchmark(sqp
  SOURCES
    hs_benchmarks.cpp
    qp36_benchmarks.cpp
    solver_adapters.cpp
    evaluation_cache.cpp
    ipopt_adapter.cpp
    nlopt_slsqp_adapter.cpp
    ${HS_DIR}/hs_problems.cpp
    ${HS_DIR}/hs_problems_001_024.cpp
    ${HS_DIR}/hs_problems_026_053.cpp
    ${HS_DIR}/hs_problems_056_119.cpp
  DEPS stance::sqp PkgConfig::IPOPT NLopt::nlopt)
target_include_directories(bench_sqp PRIVATE ${HS_DIR} ${CMAKE_CURRENT_SOURCE_DIR})

# HSnnn/stance needs the SQP driver (stance::sqp::Solver); until the sqp module
# compiles it, the benchmark runs the peers and QP36 only.
get_target_property(SQP_SOURCES stance_sqp SOURCES)
if(SQP_SOURCES MATCHES "(^|;|/)solver\\.cpp(;|$)")
  target_sources(bench_sqp PRIVATE stance_adapter.cpp)
  target_compile_definitions(bench_sqp PRIVATE STANCE_BENCH_HAS_SQP_SOLVER)
else()
  message(STATUS "bench_sqp: stance::sqp::Solver not built yet; HSnnn/stance benchmarks left out")
endif()
