magfloor_library(magfloor_control
  SOURCES derivative.cpp state_estimator.cpp coil_selection.cpp allocation.cpp safety.cpp controller.cpp from_config.cpp startup_sequence.cpp lift_check.cpp
  DEPS magfloor_magnetics magfloor_stator magfloor_geometry magfloor_config_proto Eigen3::Eigen fmt::fmt)
magfloor_gtest(control_test
  SOURCES tests/derivative_test.cpp tests/state_estimator_test.cpp tests/coil_selection_test.cpp
          tests/allocation_test.cpp tests/safety_test.cpp tests/controller_test.cpp tests/startup_sequence_test.cpp tests/lift_check_test.cpp
  DEPS magfloor_control magfloor_config)
