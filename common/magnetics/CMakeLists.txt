magfloor_library(magfloor_magnetics
  SOURCES cuboid_field.cpp magnet_array.cpp coil_integration.cpp mesh_convergence.cpp field_map.cpp wrench_table.cpp
          harmonic_model.cpp harmonic_fit.cpp harmonic_yaw_fit.cpp wrench_matrix.cpp
  DEPS magfloor_geometry magfloor_config_proto Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(magfloor_magnetics PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")

magfloor_gtest(magnetics_test
  SOURCES tests/cuboid_field_test.cpp tests/field_physics_test.cpp tests/coil_integration_test.cpp
          tests/harmonic_model_test.cpp
  DEPS magfloor_magnetics magfloor_config)

# The ground-truth table is generated data (cached in .cache/, never committed): a fixture makes it once.
add_test(NAME magnetics_table_generate COMMAND magfloor-magnetics table)
set_tests_properties(magnetics_table_generate PROPERTIES FIXTURES_SETUP magnetics_table TIMEOUT 900 LABELS data)
magfloor_gtest(magnetics_table_test SOURCES tests/wrench_table_test.cpp DEPS magfloor_magnetics magfloor_config
  TIMEOUT 300)
set_tests_properties(magnetics_table_test PROPERTIES FIXTURES_REQUIRED magnetics_table)
add_dependencies(magnetics_table_test magfloor-magnetics)
