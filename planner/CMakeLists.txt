find_package(Threads REQUIRED)

stance_add_module(planner
  SOURCES
    src/polygon.cpp
    src/robot.cpp
    src/environment.cpp
    src/scene.cpp
    src/task.cpp
    src/posture_problem.cpp
    src/posture_check.cpp
    src/balance_margin.cpp
    src/nnls.cpp
    src/reach_check.cpp
    src/posture_generator.cpp
    src/potential.cpp
    src/thread_pool.cpp
    src/job_queue.cpp
    src/posture_batch.cpp
    src/son_candidates.cpp
    src/nodes_by_surfaces.cpp
    src/scenario.cpp
    src/scenario_builder.cpp
    src/search_tree.cpp
    src/son_generation.cpp
    src/speculation.cpp
    src/path_motion.cpp
    src/plan_extraction.cpp
    src/contact_planner.cpp
    src/transition_posture.cpp
    src/swept_clearance.cpp
    src/constrained_connect.cpp
    src/motion.cpp
  PUBLIC_DEPS stance::kinematics stance::collision stance::sqp Threads::Threads)
