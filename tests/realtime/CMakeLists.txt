magfloor_gtest(no_allocation_test SOURCES no_allocation_test.cpp ../support/allocation_counter.cpp
  DEPS magfloor_drive magfloor_planner magfloor_control magfloor_config magfloor_dds magfloor_sensing magfloor_translate
       magfloor_test_support)
target_include_directories(no_allocation_test PRIVATE ${MAGFLOOR_SOURCE_ROOT})
add_dependencies(no_allocation_test mf-dds-peer)
