magfloor_benchmark(dds_bench SOURCES dds_bench.cpp DEPS magfloor_dds)
