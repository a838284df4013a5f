magfloor_library(magfloor_drive SOURCES current_loop.cpp cia402.cpp sim_backend.cpp DEPS)
magfloor_gtest(drive_test SOURCES tests/current_loop_test.cpp tests/sim_backend_test.cpp DEPS magfloor_drive Eigen3::Eigen)
