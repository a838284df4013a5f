magfloor_library(magfloor_launch SOURCES launch_plan.cpp spawn.cpp stale_shm.cpp domain_lock.cpp DEPS magfloor_config_proto)
magfloor_gtest(launch_test SOURCES tests/launch_plan_test.cpp tests/process_hygiene_test.cpp DEPS magfloor_launch magfloor_config)
