stance_add_benchmark(physics SOURCES bench_physics.cpp DEPS stance::physics ${STANCE_MUJOCO_LIBRARY})
target_include_directories(bench_physics PRIVATE ${STANCE_MUJOCO_INCLUDE_DIR})
