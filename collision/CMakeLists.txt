find_package(ccd REQUIRED CONFIG)

stance_add_module(collision
  SOURCES
    src/shape.cpp
    src/convex_hull.cpp
    src/closed_forms.cpp
    src/gjk.cpp
    src/epa.cpp
    src/penetration.cpp
    src/distance.cpp
    src/distance_jacobian.cpp
    src/collision_model.cpp
  PUBLIC_DEPS stance::kinematics
  PRIVATE_DEPS ccd)
