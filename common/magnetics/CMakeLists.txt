magfloor_library(magfloor_magnetics SOURCES cuboid_field.cpp magnet_array.cpp coil_integration.cpp field_map.cpp wrench_table.cpp DEPS Eigen3::Eigen)
magfloor_gtest(magnetics_test SOURCES tests/cuboid_field_test.cpp DEPS magfloor_magnetics)
target_compile_definitions(magfloor_magnetics PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")
