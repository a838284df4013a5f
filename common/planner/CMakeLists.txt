magfloor_library(magfloor_planner SOURCES angular_profile.cpp shapes.cpp trajectory.cpp ilc.cpp planner.cpp shape_path.cpp arguments.cpp
  DEPS magfloor_stator magfloor_quantity Eigen3::Eigen fmt::fmt)
magfloor_gtest(planner_test
  SOURCES tests/vector_ramp_test.cpp tests/shapes_test.cpp tests/trajectory_test.cpp tests/ilc_test.cpp
          tests/planner_test.cpp tests/shape_path_test.cpp tests/arguments_test.cpp tests/reference_schedule_test.cpp
  DEPS magfloor_planner)
