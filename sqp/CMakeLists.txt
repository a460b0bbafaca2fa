find_package(SuiteSparseParts REQUIRED COMPONENTS ldl camd suitesparseconfig)

stance_add_module(sqp
  SOURCES
    src/kkt_dense.cpp
    src/kkt_sparse.cpp
    src/kkt_factorization.cpp
    src/qp_null_space.cpp
    src/qp_solver.cpp
    src/test_problems.cpp
    src/damped_bfgs.cpp
    src/solver.cpp
    src/report.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS SuiteSparse::ldl SuiteSparse::camd SuiteSparse::suitesparseconfig)
