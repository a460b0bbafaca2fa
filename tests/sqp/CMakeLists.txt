# sqp test suite (CTest label "sqp").
set(SQP_TEST_SOURCES
  # QP solver, KKT factorisation and SQP driver (sqp module owner)
  kkt_factorization_test.cpp
  qp_solver_test.cpp
  qp_allocation_test.cpp
  sqp_solver_test.cpp
  sqp_solver_allocation_test.cpp
)

# === Hock-Schittkowski problem set (tests/sqp/hs_*): add its files here ===
set(SQP_HS_TEST_SOURCES
)
# === end of Hock-Schittkowski files ===

stance_add_test(sqp_tests LABEL sqp
  SOURCES ${SQP_TEST_SOURCES} ${SQP_HS_TEST_SOURCES}
  DEPS stance::sqp)
