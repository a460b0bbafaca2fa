find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

stance_add_module(planner
  SOURCES
    src/yaml_reader.cpp
    src/polygon.cpp
    src/robot.cpp
    src/environment.cpp
    src/scene.cpp
    src/task.cpp
    src/posture_problem.cpp
    src/posture_check.cpp
    src/posture_generator.cpp
    src/scenario_loader.cpp
    src/plan_writer.cpp
  PUBLIC_DEPS stance::kinematics stance::collision stance::sqp Threads::Threads
  PRIVATE_DEPS yaml-cpp)
