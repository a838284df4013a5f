// supervisor: the installation's presence on DDS. Publishes what runs (mf/system/installation, transient local),
// and reports a service whose process vanished (its mf/service/state instance lost liveliness) as an event.
#include <map>

#include <spdlog/spdlog.h>

#include "common/dds/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/service/runtime.hpp"
#include "common/translate/status.hpp"
#include "systemPubSubTypes.h"

namespace {

int run(mf::service::Runtime& rt) {
  namespace fdds = eprosima::fastdds::dds;
  mf::dds::Writer<mf::msg::InstallationInfoPubSubType> info(rt.participant(), mf::dds::kInstallationTopic, &rt.events());
  info.write(mf::translate::to_installation_info(rt.installation(), rt.participant().domain_id(), mf::dds::wall_ns()));
  // No generic health events from this reader: the loop below names the service that went away, and Fast DDS 2.9
  // reports this process's own (local) writer as not alive after one lease, which is not news.
  mf::dds::Reader<mf::msg::ServiceStatePubSubType> services(rt.participant(), mf::dds::kServiceStateTopic);
  rt.set_state(mf::service::Lifecycle::kActive, "installation " + rt.installation().name());

  std::map<fdds::InstanceHandle_t, std::string> known;  // instance handle -> service instance name
  mf::msg::ServiceState state;
  fdds::SampleInfo si;
  while (!rt.stop_requested()) {
    if (!services.wait_for_data(std::chrono::milliseconds(200))) continue;
    while (services.get()->take_next_sample(&state, &si) == ReturnCode_t::RETCODE_OK) {
      if (si.valid_data) {
        known[si.instance_handle] = state.instance().to_string();
        continue;
      }
      const auto it = known.find(si.instance_handle);
      if (it == known.end() || it->second == rt.instance()) continue;
      mf::dds::EventRecord e;
      const bool died = si.instance_state == fdds::NOT_ALIVE_NO_WRITERS_INSTANCE_STATE;
      e.severity = died ? mf::dds::EventSeverity::kError : mf::dds::EventSeverity::kInfo;
      e.kind = died ? mf::dds::EventKind::kLivelinessLost : mf::dds::EventKind::kModeChange;
      e.topic = std::string(mf::dds::kServiceStateTopic.name);
      e.text = died ? "service " + it->second + " is gone (its process stopped answering)"
                    : "service " + it->second + " stopped";
      rt.events().post(e);
      known.erase(it);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return mf::service::Runtime::main(argc, argv, "supervisor", {}, run); }
