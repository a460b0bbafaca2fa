stance_add_test(collision_tests LABEL collision
  SOURCES
    shape_sampling.cpp
    distance_test.cpp
    epa_test.cpp
    collision_model_test.cpp
  DEPS stance::collision)
