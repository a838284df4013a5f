magfloor_library(magfloor_diagnostics
  SOURCES fields.cpp sample_format.cpp content_filter.cpp stream_stats.cpp topic_health.cpp topic_pattern.cpp csv_log.cpp column_units.cpp
          soak_report.cpp installation_topics.cpp qos_match.cpp
  DEPS magfloor_config_proto nlohmann_json::nlohmann_json fmt::fmt)
magfloor_gtest(diagnostics_test
  SOURCES tests/sample_format_test.cpp tests/content_filter_test.cpp tests/stream_stats_test.cpp
          tests/topic_health_test.cpp tests/csv_log_test.cpp tests/stream_deadline_test.cpp tests/soak_report_test.cpp
          tests/installation_topics_test.cpp tests/column_units_test.cpp tests/qos_match_test.cpp
  DEPS magfloor_diagnostics magfloor_config)
target_compile_definitions(diagnostics_test PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")
