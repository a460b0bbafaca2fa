find_package(fcl REQUIRED)
stance_add_benchmark(collision SOURCES collision_bench.cpp DEPS stance::formats fcl)
