magfloor_library(magfloor_planner SOURCES angular_profile.cpp shapes.cpp DEPS Eigen3::Eigen)
magfloor_gtest(planner_test SOURCES tests/vector_ramp_test.cpp tests/shapes_test.cpp DEPS magfloor_planner)
