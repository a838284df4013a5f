magfloor_library(magfloor_drive SOURCES current_loop.cpp cia402.cpp sim_backend.cpp self_test.cpp section_controller.cpp supply.cpp from_config.cpp DEPS magfloor_config_proto)
magfloor_gtest(drive_test SOURCES tests/current_loop_test.cpp tests/sim_backend_test.cpp tests/self_test_test.cpp tests/section_controller_test.cpp DEPS magfloor_drive Eigen3::Eigen)
