magfloor_library(magfloor_translate SOURCES events.cpp DEPS magfloor_idl)
magfloor_gtest(translate_test SOURCES tests/events_test.cpp DEPS magfloor_translate)
