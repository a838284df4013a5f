magfloor_library(magfloor_plant
  SOURCES rigid_body.cpp stator_surface.cpp contact.cpp eddy_damping.cpp plant.cpp from_config.cpp camera_model.cpp laser_model.cpp sim_fault.cpp
  DEPS magfloor_magnetics magfloor_sensing magfloor_stator magfloor_geometry magfloor_config_proto magfloor_quantity Eigen3::Eigen Threads::Threads)
magfloor_gtest(plant_test
  SOURCES tests/rigid_body_test.cpp tests/plant_test.cpp tests/sensor_model_test.cpp tests/sim_fault_test.cpp
  DEPS magfloor_plant magfloor_control magfloor_config
  TIMEOUT 300)
set_tests_properties(plant_test PROPERTIES FIXTURES_REQUIRED magnetics_table)
