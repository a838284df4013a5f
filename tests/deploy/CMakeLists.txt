magfloor_gtest(deploy_test SOURCES deploy_test.cpp DEPS magfloor_launch magfloor_config magfloor_test_support LABELS deploy)
add_dependencies(deploy_test magfloor-amplifier magfloor-controller magfloor-planner magfloor-sim magfloor-supervisor
  magfloor-camera-gw magfloor-laser-gw magfloor-pose-fusion magfloor-recorder)
