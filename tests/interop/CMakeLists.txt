# Another vendor's DDS on the floor's domain (issue 25): Debian's Cyclone DDS, with the floor's types generated from
# the project's IDL by Cyclone's own idlc at build time.
find_package(CycloneDDS CONFIG REQUIRED)
set(idl_dir ${CMAKE_SOURCE_DIR}/idl)
idlc_generate(TARGET mf_cyclone_types
  FILES ${idl_dir}/common.idl ${idl_dir}/sensor.idl ${idl_dir}/pose.idl ${idl_dir}/coils.idl ${idl_dir}/command.idl
  INCLUDES ${idl_dir})
add_executable(mf-cyclone-probe cyclone_probe.c)
target_link_libraries(mf-cyclone-probe PRIVATE mf_cyclone_types CycloneDDS::ddsc)
set_target_properties(mf-cyclone-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

magfloor_gtest(interop_test SOURCES interop_test.cpp DEPS magfloor_test_support nlohmann_json::nlohmann_json
  LABELS system TIMEOUT 300)
add_dependencies(interop_test mf-cyclone-probe magfloor-launch magfloor-supervisor magfloor-spy magfloor-qos-table magfloor-sim
  magfloor-amplifier magfloor-camera-gw magfloor-pose-fusion magfloor-controller magfloor-planner)
set_tests_properties(interop_test PROPERTIES FIXTURES_REQUIRED magnetics_table)
