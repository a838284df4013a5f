magfloor_library(magfloor_status SOURCES system_status.cpp event_log.cpp DEPS nlohmann_json::nlohmann_json fmt::fmt)
magfloor_gtest(status_test SOURCES tests/system_status_test.cpp tests/event_log_test.cpp DEPS magfloor_status)
