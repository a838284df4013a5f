add_library(magfloor_geometry INTERFACE)
target_include_directories(magfloor_geometry INTERFACE ${MAGFLOOR_SOURCE_ROOT})
target_link_libraries(magfloor_geometry INTERFACE Eigen3::Eigen)
magfloor_gtest(geometry_test SOURCES tests/euler_test.cpp DEPS magfloor_geometry)
