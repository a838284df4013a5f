magfloor_library(magfloor_service SOURCES runtime.cpp fastdds_log.cpp
  DEPS magfloor_dds magfloor_config magfloor_realtime CLI11::CLI11 spdlog::spdlog)
