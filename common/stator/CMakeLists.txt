magfloor_library(magfloor_stator SOURCES coil_map.cpp DEPS magfloor_config_proto Eigen3::Eigen)
magfloor_gtest(stator_test SOURCES tests/coil_map_test.cpp DEPS magfloor_stator magfloor_config)
