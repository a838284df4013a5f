add_executable(mf-dds-peer dds_peer_main.cpp)
target_link_libraries(mf-dds-peer PRIVATE magfloor_dds magfloor_warnings)
target_include_directories(mf-dds-peer PRIVATE ${MAGFLOOR_SOURCE_ROOT})
set_target_properties(mf-dds-peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

magfloor_gtest(dds_contract_test SOURCES contract_test.cpp shm_cleaner_race_test.cpp
  DEPS magfloor_dds magfloor_config magfloor_test_support LABELS service TIMEOUT 180)
add_dependencies(dds_contract_test mf-dds-peer)

magfloor_gtest(topic_table_test SOURCES topic_table_test.cpp
  DEPS magfloor_dds magfloor_config magfloor_introspection magfloor_test_support)

# The spy and recorder tests: a peer that writes known values, one of them of a type the spy is not built with.
magfloor_idl_library(mf_probe_idl IDLS probe.idl)
add_executable(mf-spy-peer spy_peer_main.cpp)
target_link_libraries(mf-spy-peer PRIVATE magfloor_dds mf_probe_idl magfloor_warnings)
target_include_directories(mf-spy-peer PRIVATE ${MAGFLOOR_SOURCE_ROOT})
set_target_properties(mf-spy-peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
magfloor_gtest(spy_test SOURCES spy_test.cpp
  DEPS magfloor_dds magfloor_diagnostics magfloor_test_support nlohmann_json::nlohmann_json LABELS service TIMEOUT 240)
add_dependencies(spy_test mf-spy-peer magfloor-spy magfloor-recorder)

magfloor_gtest(fixed_layout_test SOURCES fixed_layout_test.cpp DEPS magfloor_introspection magfloor_test_support)

magfloor_gtest(spy_churn_test SOURCES spy_churn_test.cpp DEPS magfloor_test_support nlohmann_json::nlohmann_json LABELS service TIMEOUT 400)
add_dependencies(spy_churn_test mf-spy-peer magfloor-spy magfloor-spy-asan)
