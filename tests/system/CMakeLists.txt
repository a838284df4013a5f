magfloor_gtest(system_up_test SOURCES up_test.cpp
  DEPS magfloor_test_support nlohmann_json::nlohmann_json LABELS system TIMEOUT 900)
add_dependencies(system_up_test magfloor-launch magfloor-supervisor magfloorctl magfloor-magnetics magfloor-sim
  magfloor-amplifier magfloor-camera-gw magfloor-pose-fusion magfloor-controller magfloor-planner)

magfloor_gtest(planner_service_test SOURCES planner_service_test.cpp
  DEPS magfloor_test_support magfloor_dds magfloor_planner LABELS service TIMEOUT 180)
add_dependencies(planner_service_test magfloor-planner magfloorctl)

magfloor_gtest(amplifier_system_test SOURCES amplifier_test.cpp
  DEPS magfloor_test_support magfloor_dds magfloor_config magfloor_realtime LABELS system TIMEOUT 240)
add_dependencies(amplifier_system_test magfloor-amplifier magfloorctl mf-dds-peer)

magfloor_gtest(levitation_system_test SOURCES levitation_test.cpp
  DEPS magfloor_test_support magfloor_dds nlohmann_json::nlohmann_json LABELS system TIMEOUT 240)
add_dependencies(levitation_system_test magfloor-launch magfloor-supervisor magfloorctl magfloor-sim magfloor-amplifier
  magfloor-camera-gw magfloor-pose-fusion magfloor-controller magfloor-planner)
set_tests_properties(levitation_system_test system_up_test PROPERTIES FIXTURES_REQUIRED magnetics_table)

magfloor_gtest(multihost_test SOURCES multihost_test.cpp
  DEPS magfloor_test_support magfloor_config nlohmann_json::nlohmann_json LABELS system TIMEOUT 420)
add_dependencies(multihost_test magfloor-supervisor magfloorctl magfloor-sim magfloor-amplifier
  magfloor-camera-gw magfloor-pose-fusion magfloor-controller magfloor-planner)
set_tests_properties(multihost_test PROPERTIES FIXTURES_REQUIRED magnetics_table)

# The suite's soak (issue 17): three minutes levitating under goals, shapes and diagnostics clients joining and
# leaving; magfloor-soak fails on a shut-off, a refused motion, a failed diagnostics round, or a service's memory
# grown by 1 MB after its first minute. Its report is left beside the build.
add_test(NAME soak_test COMMAND magfloor-soak --minutes 3 --domain 97 --out ${CMAKE_BINARY_DIR}/soak_test.json)
set_tests_properties(soak_test PROPERTIES FIXTURES_REQUIRED magnetics_table LABELS system TIMEOUT 480)

# Every command of the READMEs' fenced blocks, as printed, against ./magfloor up (issue 26).
magfloor_gtest(readme_test SOURCES readme_test.cpp DEPS magfloor_test_support LABELS system TIMEOUT 900)
add_dependencies(readme_test magfloor-launch magfloor-supervisor magfloorctl magfloor-spy magfloor-recorder magfloor-sim
  magfloor-amplifier magfloor-camera-gw magfloor-pose-fusion magfloor-controller magfloor-planner)
set_tests_properties(readme_test PROPERTIES FIXTURES_REQUIRED magnetics_table)

# A service's shared-memory listener made to spin (Fast DDS 2.9), found and put aside (issue 26).
magfloor_gtest(transport_spin_test SOURCES transport_spin_test.cpp DEPS magfloor_test_support LABELS system TIMEOUT 120)
add_dependencies(transport_spin_test magfloor-supervisor magfloorctl mf-dds-peer)

# The prototype with DDS Security on, and the participants that must not get in or must not write (issue 20).
magfloor_gtest(security_system_test SOURCES security_test.cpp DEPS magfloor_test_support LABELS system TIMEOUT 400)
add_dependencies(security_system_test magfloor-launch magfloor-supervisor magfloorctl magfloor-spy magfloor-sim
  magfloor-amplifier magfloor-camera-gw magfloor-pose-fusion magfloor-controller magfloor-planner magfloor-security
  mf-dds-peer)
set_tests_properties(security_system_test PROPERTIES FIXTURES_REQUIRED magnetics_table)
