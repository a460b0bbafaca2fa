# sqp test suite (CTest label "sqp").
set(SQP_TEST_SOURCES
  # QP solver, KKT factorisation and SQP driver (sqp module owner)
  kkt_factorization_test.cpp
  qp_solver_test.cpp
  qp_allocation_test.cpp
  sqp_solver_test.cpp
  sqp_solver_allocation_test.cpp
  sqp_exact_hessian_test.cpp
)

# === Hock-Schittkowski problem set (tests/sqp/hs_*): add its files here ===
# hs_solve_test.cpp holds the known misses (HS016, HS020, HS097, HS098: another local
# minimum from the standard start; see sqp/README.md) to the minimum they reach.
set(SQP_HS_TEST_SOURCES
  hs_problems.cpp
  hs_problems_001_024.cpp
  hs_problems_026_053.cpp
  hs_problems_056_119.cpp
  hs_test.cpp
  hs_solve_test.cpp
)
# === end of Hock-Schittkowski files ===

stance_add_test(sqp_tests LABEL sqp
  SOURCES ${SQP_TEST_SOURCES} ${SQP_HS_TEST_SOURCES}
  DEPS stance::sqp)
