# Introspection of a running domain: what the spy and the recorder are built on (DDS here, the logic they share
# in common/diagnostics).
magfloor_library(magfloor_introspection
  SOURCES dynamic_fields.cpp fixed_layout.cpp raw_type.cpp domain_graph.cpp topic_tap.cpp domain_observer.cpp spy.cpp recorder.cpp
          qos_table.cpp
  DEPS magfloor_dds magfloor_diagnostics magfloor_config nlohmann_json::nlohmann_json)
