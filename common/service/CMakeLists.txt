magfloor_library(magfloor_crash_report SOURCES crash_report.cpp thread_dump.cpp DEPS magfloor_realtime fmt::fmt ${CMAKE_DL_LIBS})
magfloor_library(magfloor_service SOURCES runtime.cpp fastdds_log.cpp
  DEPS magfloor_dds magfloor_config magfloor_realtime magfloor_crash_report CLI11::CLI11 spdlog::spdlog)
magfloor_gtest(crash_report_test SOURCES tests/crash_report_test.cpp tests/thread_dump_test.cpp DEPS magfloor_crash_report)
# thread_dump_test names its own functions in a stack, as dladdr finds them: exported.
set_target_properties(crash_report_test PROPERTIES ENABLE_EXPORTS ON)
