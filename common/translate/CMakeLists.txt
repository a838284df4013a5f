magfloor_library(magfloor_translate SOURCES events.cpp status.cpp enum_legend.cpp planner.cpp amplifier.cpp sensing.cpp controller.cpp sim.cpp
  DEPS magfloor_idl magfloor_status magfloor_config_proto magfloor_planner magfloor_drive magfloor_sensing magfloor_control
       magfloor_plant)
magfloor_gtest(translate_test SOURCES tests/enum_legend_test.cpp tests/events_test.cpp tests/status_test.cpp tests/sensing_test.cpp tests/controller_test.cpp
  DEPS magfloor_translate magfloor_config)
