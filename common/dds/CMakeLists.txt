magfloor_library(magfloor_dds
  SOURCES participant.cpp peer_log.cpp listeners.cpp type_objects.cpp event_publisher.cpp section_filter.cpp filter_gate.cpp
    command_client.cpp dds_vendor.cpp
  DEPS magfloor_idl magfloor_translate magfloor_realtime magfloor_launch magfloor_security spdlog::spdlog fmt::fmt)
target_compile_definitions(magfloor_dds PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")
magfloor_gtest(reply_cache_test SOURCES tests/reply_cache_test.cpp DEPS magfloor_dds)
magfloor_gtest(dds_vendor_test SOURCES tests/dds_vendor_test.cpp DEPS magfloor_dds)
magfloor_gtest(filter_gate_test SOURCES tests/filter_gate_test.cpp DEPS magfloor_dds)
