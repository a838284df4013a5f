// The thesis experiments' fast subset on prototype64-camera (issue 11's CI check): step-x, step-z, latency and a
// three-iteration ILC, through the same harness and code as ./magfloor experiment, against the thesis's figures.
#include <map>

#include <gtest/gtest.h>

#include "common/config/loader.hpp"
#include "common/experiment/experiments.hpp"

namespace {

namespace mx = mf::experiment;

struct Subset : ::testing::Test {
  static mx::ExperimentResult run(const std::string& name, int iterations = 0) {
    static const auto model = mf::magnetics::HarmonicModel::load(mf::magnetics::default_harmonic_model_path());
    mx::ExperimentContext c;
    c.installation = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                        "/deploy/config/prototype64-camera.textproto");
    static const auto plant = mf::plant::load_plant_models(c.installation);
    c.models = plant;
    c.model = &model;
    c.iterations = iterations;
    auto r = mx::run_experiment(name, c);
    EXPECT_EQ(r.failure, "") << name << " did not finish: the mover did not levitate through it";
    return r;
  }
  static double get(const std::vector<std::pair<std::string, double>>& v, const std::string& k) {
    for (const auto& [name, value] : v)
      if (name == k) return value;
    ADD_FAILURE() << "no metric " << k;
    return std::nan("");
  }
};

TEST_F(Subset, StepInZRisesLikeTheThesis) {
  const auto r = run("step-z");
  const double rise = get(r.metrics, "rise_time_s"), thesis = get(r.thesis, "rise_time_s");
  EXPECT_NEAR(rise, thesis, 0.5 * thesis);
  EXPECT_LT(get(r.metrics, "overshoot_pct"), 2 * get(r.thesis, "overshoot_pct"));
}

TEST_F(Subset, StepInXRisesLikeTheThesisAndOvershootsLessThanFivePercent) {
  const auto r = run("step-x");
  const double rise = get(r.metrics, "rise_time_s"), thesis = get(r.thesis, "rise_time_s");
  EXPECT_NEAR(rise, thesis, 0.5 * thesis);
  EXPECT_LT(get(r.metrics, "overshoot_pct"), 5.0);
}

TEST_F(Subset, LatencyIsBetweenFiveAndNineMilliseconds) {
  const auto r = run("latency");
  for (const char* k : {"latency_1mm_ms", "latency_4mm_ms", "latency_8mm_ms"}) {
    EXPECT_GT(get(r.metrics, k), 5.0) << k;
    EXPECT_LT(get(r.metrics, k), 9.0) << k;
  }
  // §6.2: the bigger steps take longer, the amplifiers slewing to larger currents.
  EXPECT_LT(get(r.metrics, "latency_1mm_ms"), get(r.metrics, "latency_8mm_ms"));
}

TEST_F(Subset, LearningReducesTheErrorFromTheFirstToTheThirdIteration) {
  const auto r = run("ilc", 3);
  EXPECT_LT(get(r.metrics, "mae_x_mm_xramp_iteration_3"), get(r.metrics, "mae_x_mm_xramp_iteration_1"));
  EXPECT_LT(get(r.metrics, "mae_xy_mm_circle_iteration_3"), get(r.metrics, "mae_xy_mm_circle_iteration_1"));
}

}  // namespace
