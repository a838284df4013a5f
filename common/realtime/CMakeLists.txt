add_library(magfloor_realtime INTERFACE)
target_include_directories(magfloor_realtime INTERFACE ${MAGFLOOR_SOURCE_ROOT})
magfloor_gtest(realtime_test SOURCES tests/triple_buffer_test.cpp DEPS magfloor_realtime Threads::Threads)
