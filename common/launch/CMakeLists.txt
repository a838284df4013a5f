magfloor_library(magfloor_launch SOURCES launch_plan.cpp spawn.cpp stale_shm.cpp domain_lock.cpp process_stats.cpp
  local_stack.cpp realtime_cores.cpp DEPS magfloor_config magfloor_realtime fmt::fmt)
magfloor_gtest(launch_test SOURCES tests/launch_plan_test.cpp tests/process_hygiene_test.cpp
  tests/realtime_cores_test.cpp DEPS magfloor_launch magfloor_config)
