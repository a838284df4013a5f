magfloor_library(magfloor_sensing
  SOURCES vicon_codec.cpp laser_codec.cpp laser_geometry.cpp laser_solver.cpp laser_calibration.cpp pose_fusion.cpp fusion_config.cpp
  DEPS magfloor_geometry magfloor_config_proto nlohmann_json::nlohmann_json Eigen3::Eigen)
magfloor_gtest(sensing_test
  SOURCES tests/vicon_codec_test.cpp tests/laser_codec_test.cpp tests/laser_solver_test.cpp tests/pose_fusion_test.cpp
  DEPS magfloor_sensing magfloor_config)
