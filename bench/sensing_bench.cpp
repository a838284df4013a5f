// The sensing path's per-frame costs (issue 6): one Vicon object-stream datagram decoded (goal <= 1 us median)
// and one laser solve of §5.3 from eight displacements to the 6-D pose in global coordinates (goal <= 5 us).
#include <benchmark/benchmark.h>

#include <cstring>

#include "common/config/loader.hpp"
#include "common/geometry/euler.hpp"
#include "common/sensing/laser_solver.hpp"
#include "common/sensing/vicon_codec.hpp"

namespace {

void BM_ViconDecodeOneObject(benchmark::State& state) {
  mf::sensing::ViconFrame f;
  f.frame_number = 12345;
  f.count = 1;
  std::strcpy(f.objects[0].name.data(), "mover0");
  f.objects[0].translation_mm[0] = 12.5;
  f.objects[0].rotation_rad[2] = 0.3;
  uint8_t buf[1024];
  const size_t n = mf::sensing::encode_vicon(f, buf, sizeof buf);
  mf::sensing::ViconFrame out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mf::sensing::decode_vicon(buf, n, out));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ViconDecodeOneObject);

void BM_LaserSolve(benchmark::State& state) {
  const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                       "/deploy/config/prototype64-laser.textproto");
  const auto rig = mf::sensing::laser_rig(inst.sensors().laser());
  mf::sensing::PoseInFrame pose;
  pose.position_m = {0.012, -0.008, 0.0005};
  pose.mover_to_frame = mf::geometry::rotation_xyz(0.002, -0.001, 0.05);
  const auto r = mf::sensing::expected_readings(rig, pose);
  double h[8];
  bool valid[8];
  for (int k = 0; k < 8; ++k) {
    h[k] = r[k].displacement_m;
    valid[k] = r[k].valid;
  }
  if (state.range(0) > 0) valid[state.range(0) - 1] = false;  // one head obstructed
  for (auto _ : state) {
    const auto s = mf::sensing::solve_laser_pose(rig, h, valid);
    benchmark::DoNotOptimize(s.position_in_global_m.data());
  }
}
BENCHMARK(BM_LaserSolve)->Arg(0)->Arg(5)->Unit(benchmark::kMicrosecond);  // all eight; head 5 obstructed

}  // namespace
