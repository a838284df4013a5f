magfloor_library(magfloor_sensing SOURCES vicon_codec.cpp DEPS)
magfloor_gtest(sensing_test SOURCES tests/vicon_codec_test.cpp DEPS magfloor_sensing)
