magfloor_library(magfloor_crash_report SOURCES crash_report.cpp)
magfloor_library(magfloor_service SOURCES runtime.cpp fastdds_log.cpp
  DEPS magfloor_dds magfloor_config magfloor_realtime magfloor_crash_report CLI11::CLI11 spdlog::spdlog)
magfloor_gtest(crash_report_test SOURCES tests/crash_report_test.cpp DEPS magfloor_crash_report)
