magfloor_benchmark(dds_bench SOURCES dds_bench.cpp DEPS magfloor_dds)
magfloor_benchmark(magnetics_bench SOURCES magnetics_bench.cpp DEPS magfloor_magnetics magfloor_config)
target_compile_definitions(magnetics_bench PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")
