stance_add_benchmark(planner SOURCES bench_planner.cpp DEPS stance::formats)
