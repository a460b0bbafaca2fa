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

# GCC turns the column-wise zeroing inside Eigen's products on sub-blocks into one
# memset call per column (about 150 per factorisation); inline stores are cheaper here.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/qp_null_space.cpp PROPERTIES COMPILE_OPTIONS -fno-tree-loop-distribute-patterns)
endif()
