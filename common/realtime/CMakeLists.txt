magfloor_library(magfloor_realtime SOURCES thread_policy.cpp flow_priority.cpp memory_monitor_placement.cpp host_stall_probe.cpp shared_memory_prefault.cpp core_keep_awake.cpp spin_watch.cpp DEPS Threads::Threads)
magfloor_gtest(realtime_test SOURCES tests/triple_buffer_test.cpp tests/thread_policy_test.cpp tests/mailbox_test.cpp
  tests/loop_timing_test.cpp tests/shared_memory_prefault_test.cpp tests/core_keep_awake_test.cpp tests/memory_monitor_placement_test.cpp
  tests/spin_watch_test.cpp tests/host_stall_probe_test.cpp tests/flow_priority_test.cpp
  DEPS magfloor_realtime)
