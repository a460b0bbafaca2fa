# The physics check (`stance simulate`): plans played in MuJoCo 2.2.2 (Debian's
# libmujoco-dev, the C library). Debian's mujoco::mujoco imported target lists an
# include directory that does not exist, so the library and header are found directly.
find_library(STANCE_MUJOCO_LIBRARY mujoco)
find_path(STANCE_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(NOT STANCE_MUJOCO_LIBRARY OR NOT STANCE_MUJOCO_INCLUDE_DIR)
  message(FATAL_ERROR "stance physics: MuJoCo not found. Run scripts/install-deps.sh (apt-get install libmujoco-dev).")
endif()

find_package(nlohmann_json 3.10 REQUIRED)

stance_add_module(physics
  SOURCES
    src/mjcf_writer.cpp
    src/mujoco_model.cpp
    src/plan_reference.cpp
    src/plan_simulation.cpp
    src/report_json.cpp
  PUBLIC_DEPS stance::planner stance::formats
  PRIVATE_DEPS ${STANCE_MUJOCO_LIBRARY} nlohmann_json::nlohmann_json)
target_include_directories(stance_physics PRIVATE ${STANCE_MUJOCO_INCLUDE_DIR})

