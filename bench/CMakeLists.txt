magfloor_benchmark(dds_bench SOURCES dds_bench.cpp DEPS magfloor_dds)
magfloor_benchmark(magnetics_bench SOURCES magnetics_bench.cpp DEPS magfloor_magnetics magfloor_config)
target_compile_definitions(magnetics_bench PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")
magfloor_benchmark(realtime_bench SOURCES realtime_bench.cpp DEPS magfloor_drive magfloor_planner)
magfloor_benchmark(controller_bench SOURCES controller_bench.cpp DEPS magfloor_control magfloor_config)
target_compile_definitions(controller_bench PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")
magfloor_benchmark(plant_bench SOURCES plant_bench.cpp DEPS magfloor_plant magfloor_config)
target_compile_definitions(plant_bench PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")
magfloor_benchmark(sensing_bench SOURCES sensing_bench.cpp DEPS magfloor_sensing magfloor_config)
target_compile_definitions(sensing_bench PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")
magfloor_benchmark(harness_bench SOURCES harness_bench.cpp DEPS magfloor_harness magfloor_config)
target_compile_definitions(harness_bench PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")

# Pose -> coil target across processes and hosts (issue 10): the probe processes live in tests/, the table here.
add_executable(mf-latency-probe latency/latency_probe_main.cpp)
target_link_libraries(mf-latency-probe PRIVATE magfloor_dds magfloor_control magfloor_config magfloor_warnings)
target_compile_definitions(mf-latency-probe PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")
set_target_properties(mf-latency-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
magfloor_benchmark(latency_bench SOURCES latency_bench.cpp DEPS magfloor_test_support magfloor_realtime)
add_dependencies(latency_bench mf-latency-probe)

# Each service's CPU while an installation levitates, beside a bare Fast DDS relay (issue 17).
magfloor_benchmark(cpu_budget_bench SOURCES cpu_budget_bench.cpp DEPS magfloor_test_support magfloor_dds magfloor_launch)
target_compile_definitions(cpu_budget_bench PRIVATE MAGFLOOR_SOURCE_ROOT="${MAGFLOOR_SOURCE_ROOT}")
add_dependencies(cpu_budget_bench mf-latency-probe magfloor-launch magfloor-supervisor magfloor-sim magfloor-amplifier
  magfloor-camera-gw magfloor-pose-fusion magfloor-controller magfloor-planner)
