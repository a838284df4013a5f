// Cost of what every 1 kHz service does on its hot path through DDS: one synchronous write of the largest
// high-rate sample (a section's coil targets) with a reader in another participant, and the take on the other side.
#include <benchmark/benchmark.h>

#include <thread>

#include "coilsPubSubTypes.h"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"

namespace {

mf::dds::ParticipantOptions options(const char* name) {
  mf::dds::ParticipantOptions o;
  o.domain_id = 231;
  o.name = name;
  return o;
}

void BM_CoilTargetsWriteAndTake(benchmark::State& state) {
  mf::dds::Participant writer_side(options("bench/writer"));
  mf::dds::Participant reader_side(options("bench/reader"));
  mf::dds::Writer<mf::msg::CoilTargetsPubSubType> writer(writer_side, mf::dds::kCoilTargetsTopic);
  mf::dds::Reader<mf::msg::CoilTargetsPubSubType> reader(reader_side, mf::dds::kCoilTargetsTopic);
  if (!writer.wait_for_readers(1, std::chrono::seconds(10))) {
    state.SkipWithError("reader never matched");
    return;
  }
  mf::msg::CoilTargets sample;
  sample.coil_count(96);
  for (int i = 0; i < 96; ++i) sample.current_a()[i] = 0.1f * static_cast<float>(i);
  mf::msg::CoilTargets received;
  uint64_t lost = 0;
  for (auto _ : state) {
    sample.cycle(sample.cycle() + 1);
    writer.write(sample);
    if (!reader.wait_for_data(std::chrono::milliseconds(20)) || !reader.take(received)) ++lost;
  }
  state.counters["lost"] = static_cast<double>(lost);
}
BENCHMARK(BM_CoilTargetsWriteAndTake)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
