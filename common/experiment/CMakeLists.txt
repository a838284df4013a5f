magfloor_library(magfloor_experiment
  SOURCES series.cpp metrics.cpp lab.cpp steps.cpp motion.cpp ilc.cpp experiments.cpp output.cpp
  DEPS magfloor_harness magfloor_config nlohmann_json::nlohmann_json fmt::fmt)
magfloor_gtest(experiment_test SOURCES tests/metrics_test.cpp tests/series_test.cpp DEPS magfloor_experiment)
