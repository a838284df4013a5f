add_executable(mf-dds-peer dds_peer_main.cpp)
target_link_libraries(mf-dds-peer PRIVATE magfloor_dds magfloor_warnings)
target_include_directories(mf-dds-peer PRIVATE ${MAGFLOOR_SOURCE_ROOT})
set_target_properties(mf-dds-peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

magfloor_gtest(dds_contract_test SOURCES contract_test.cpp
  DEPS magfloor_dds magfloor_config magfloor_test_support LABELS service TIMEOUT 180)
add_dependencies(dds_contract_test mf-dds-peer)

magfloor_gtest(topic_table_test SOURCES topic_table_test.cpp DEPS magfloor_dds magfloor_config magfloor_test_support)
