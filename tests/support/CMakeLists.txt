add_library(magfloor_test_support STATIC process.cpp ctl.cpp testbed.cpp security.cpp)
target_link_libraries(magfloor_test_support PUBLIC magfloor_launch)
target_include_directories(magfloor_test_support PUBLIC ${MAGFLOOR_SOURCE_ROOT})
target_compile_definitions(magfloor_test_support PUBLIC
  MAGFLOOR_BIN_DIR="${CMAKE_BINARY_DIR}/bin" MAGFLOOR_TEST_BIN_DIR="${CMAKE_BINARY_DIR}/tests"
  MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")
