stance_add_benchmark(motion SOURCES bench_motion.cpp DEPS stance::formats)
