// magfloorctl (./magfloor ctl): the command-line client over DDS.
//   status [--json] [--watch]   one line per mover and per section
//   services                    the services that answer, with their state
//   events [--follow]           the event log (the last 256 are kept by every writer)
//   ping                        every service answers; exit 1 if none does
// Commands that get no answer within --timeout say so and exit 1.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "coilsPubSubTypes.h"
#include "commandPubSubTypes.h"
#include "common/config/loader.hpp"
#include "common/dds/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/service/fastdds_log.hpp"
#include "common/translate/events.hpp"
#include "common/translate/status.hpp"
#include "controllerPubSubTypes.h"
#include "posePubSubTypes.h"
#include "systemPubSubTypes.h"

namespace {

using namespace std::chrono_literals;
namespace fdds = eprosima::fastdds::dds;

struct Options {
  std::string installation = "prototype64-camera";
  std::string config_file;
  std::optional<uint32_t> domain;
  double timeout_s = 3.0;
  bool json = false;
  bool watch = false;
  bool follow = false;
};

uint32_t resolve_domain(const Options& o) {
  if (o.domain) return *o.domain;
  const auto file = o.config_file.empty()
                        ? mf::config::find_installation(o.installation, mf::config::default_config_dirs()).string()
                        : o.config_file;
  return mf::config::load_installation_file(file).network().domain_id();
}

std::unique_ptr<mf::dds::Participant> make_participant(uint32_t domain) {
  mf::dds::ParticipantOptions p;
  p.domain_id = domain;
  p.name = "magfloorctl/" + std::to_string(getpid());
  return std::make_unique<mf::dds::Participant>(p);
}

std::chrono::milliseconds timeout_of(const Options& o) {
  return std::chrono::milliseconds(static_cast<int64_t>(o.timeout_s * 1000));
}

int no_answer(uint32_t domain, const Options& o) {
  std::fprintf(stderr, "magfloorctl: no MagFloor system answered on DDS domain %u within %.1f s (is ./magfloor up running?)\n",
               domain, o.timeout_s);
  return 1;
}

// Everything `status` and `services` read.
struct StatusReaders {
  explicit StatusReaders(mf::dds::Participant& p)
      : installation(p, mf::dds::kInstallationTopic),
        services(p, mf::dds::kServiceStateTopic),
        poses(p, mf::dds::kPoseTopic),
        controllers(p, mf::dds::kControllerStatusTopic),
        feedback(p, mf::dds::kCoilFeedbackTopic) {}

  void drain(mf::status::SystemStatus& s) {
    mf::msg::InstallationInfo info;
    while (installation.take(info)) mf::translate::apply(info, s);
    mf::msg::ServiceState state;
    fdds::SampleInfo si;
    while (services.get()->take_next_sample(&state, &si) == ReturnCode_t::RETCODE_OK) {
      if (si.valid_data) {
        names[si.instance_handle] = state.instance().to_string();
        if (state.state() == mf::msg::LIFECYCLE_STOPPING) mf::translate::remove_service(names[si.instance_handle], s);
        else mf::translate::apply(state, s);
      } else if (names.count(si.instance_handle)) {
        mf::translate::remove_service(names[si.instance_handle], s);  // gone: disposed or no longer alive
      }
    }
    mf::msg::MoverPose pose;
    while (poses.take(pose)) mf::translate::apply(pose, s);
    mf::msg::ControllerStatus cs;
    while (controllers.take(cs)) mf::translate::apply(cs, s);
    mf::msg::CoilFeedback fb;
    while (feedback.take(fb)) mf::translate::apply(fb, s);
  }

  mf::dds::Reader<mf::msg::InstallationInfoPubSubType> installation;
  mf::dds::Reader<mf::msg::ServiceStatePubSubType> services;
  mf::dds::Reader<mf::msg::MoverPosePubSubType> poses;
  mf::dds::Reader<mf::msg::ControllerStatusPubSubType> controllers;
  mf::dds::Reader<mf::msg::CoilFeedbackPubSubType> feedback;
  std::map<fdds::InstanceHandle_t, std::string> names;
};

// Waits for the supervisor's installation sample, then lets the streams fill in.
bool collect(StatusReaders& r, mf::status::SystemStatus& s, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!s.installation && std::chrono::steady_clock::now() < until) {
    r.installation.wait_for_data(50ms);
    r.drain(s);
  }
  if (!s.installation) return false;
  std::this_thread::sleep_for(300ms);
  r.drain(s);
  return true;
}

void print_status(const mf::status::SystemStatus& s, const Options& o) {
  if (o.json) std::printf("%s\n", mf::status::render_json(s).dump().c_str());
  else std::printf("%s", mf::status::render_text(s).c_str());
  std::fflush(stdout);
}

int cmd_status(const Options& o, uint32_t domain) {
  auto participant = make_participant(domain);
  StatusReaders readers(*participant);
  mf::status::SystemStatus status;
  if (!collect(readers, status, timeout_of(o))) return no_answer(domain, o);
  if (!o.watch) {
    print_status(status, o);
    return 0;
  }
  while (true) {
    if (!o.json) std::printf("\033[H\033[2J");
    print_status(status, o);
    std::this_thread::sleep_for(500ms);
    status.movers.clear();
    status.sections.clear();
    readers.drain(status);
  }
}

int cmd_services(const Options& o, uint32_t domain) {
  auto participant = make_participant(domain);
  StatusReaders readers(*participant);
  mf::status::SystemStatus status;
  if (!collect(readers, status, timeout_of(o))) return no_answer(domain, o);
  if (o.json) {
    std::printf("%s\n", mf::status::render_json(status)["services"].dump().c_str());
  } else {
    for (const auto& svc : status.services)
      std::printf("%-16s %-10s %-12s pid %-7d host %s %s\n", svc.instance.c_str(), svc.state.c_str(),
                  svc.service.c_str(), svc.pid, svc.host.c_str(), svc.detail.c_str());
  }
  return 0;
}

std::string clock_text(int64_t ns) {
  const time_t secs = static_cast<time_t>(ns / 1'000'000'000);
  tm t{};
  localtime_r(&secs, &t);
  return fmt::format("{:02}:{:02}:{:02}.{:03}", t.tm_hour, t.tm_min, t.tm_sec, (ns / 1'000'000) % 1000);
}

int cmd_events(const Options& o, uint32_t domain) {
  auto participant = make_participant(domain);
  mf::dds::Reader<mf::msg::EventPubSubType> events(*participant, mf::dds::kEventsTopic);
  const auto until = std::chrono::steady_clock::now() + timeout_of(o);
  bool any = false;
  while (o.follow || std::chrono::steady_clock::now() < until) {
    events.wait_for_data(100ms);
    mf::msg::Event e;
    while (events.take(e)) {
      any = true;
      const auto r = mf::translate::from_msg(e);
      if (o.json) {
        std::printf("%s\n", nlohmann::json{{"time_ns", r.measured_ns}, {"source", e.source().to_string()},
                                           {"severity", mf::translate::severity_name(r.severity)},
                                           {"kind", mf::translate::kind_name(r.kind)}, {"topic", r.topic},
                                           {"mover_id", r.mover_id}, {"section_id", r.section_id},
                                           {"count", r.count}, {"text", r.text}}
                                .dump()
                                .c_str());
      } else {
        std::printf("%s %-7s %-16s %-15s %s\n", clock_text(r.measured_ns).c_str(), mf::translate::severity_name(r.severity),
                    e.source().c_str(), mf::translate::kind_name(r.kind), r.text.c_str());
      }
      std::fflush(stdout);
    }
  }
  if (!any) std::fprintf(stderr, "magfloorctl: no events on DDS domain %u within %.1f s\n", domain, o.timeout_s);
  return 0;
}

int cmd_ping(const Options& o, uint32_t domain) {
  auto participant = make_participant(domain);
  mf::dds::Writer<mf::msg::CommandPubSubType> commands(*participant, mf::dds::kCommandTopic);
  mf::dds::Reader<mf::msg::CommandReplyPubSubType> replies(*participant, mf::dds::kCommandReplyTopic);
  const auto until = std::chrono::steady_clock::now() + timeout_of(o);
  // Reliable, volatile: wait until the services' command readers are matched before asking.
  commands.wait_for_readers(1, timeout_of(o));
  std::this_thread::sleep_for(200ms);
  mf::msg::Command cmd;
  cmd.request_id(static_cast<uint64_t>(mf::dds::wall_ns()));
  cmd.sender(participant->name());
  cmd.target_service("*");
  cmd.mover_id(-1);
  cmd.section_id(-1);
  cmd.kind(mf::msg::CMD_PING);
  commands.write(cmd);
  int answers = 0;
  while (std::chrono::steady_clock::now() < until) {
    replies.wait_for_data(100ms);
    mf::msg::CommandReply r;
    while (replies.take(r)) {
      if (r.request_id() != cmd.request_id()) continue;
      ++answers;
      std::printf("%-16s %s\n", r.responder().c_str(), r.message().c_str());
    }
  }
  if (answers == 0) return no_answer(domain, o);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"MagFloor command-line client"};
  app.require_subcommand(1);
  app.fallthrough();  // --domain and --timeout may follow the subcommand
  app.add_option("--installation", o.installation, "installation whose DDS domain to use")->capture_default_str();
  app.add_option("--config", o.config_file, "installation file");
  app.add_option("--domain", o.domain, "DDS domain id (overrides the installation's)");
  app.add_option("--timeout", o.timeout_s, "seconds to wait for an answer")->capture_default_str();
  auto* status = app.add_subcommand("status", "one line per mover and per section");
  status->add_flag("--json", o.json, "print JSON");
  status->add_flag("--watch", o.watch, "refresh twice a second");
  auto* services = app.add_subcommand("services", "the services that answer");
  services->add_flag("--json", o.json, "print JSON");
  auto* events = app.add_subcommand("events", "the event log");
  events->add_flag("--follow", o.follow, "keep printing new events");
  events->add_flag("--json", o.json, "one JSON object per line");
  app.add_subcommand("ping", "every service answers");
  CLI11_PARSE(app, argc, argv);

  uint32_t domain = 0;
  try {
    domain = resolve_domain(o);
  } catch (const mf::config::ConfigError& e) {
    std::fprintf(stderr, "magfloorctl: %s\n", e.what());
    return 2;
  }
  mf::service::route_fastdds_log_to_spdlog();
  try {
    if (*status) return cmd_status(o, domain);
    if (*services) return cmd_services(o, domain);
    if (*events) return cmd_events(o, domain);
    return cmd_ping(o, domain);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "magfloorctl: %s\n", e.what());
    return 1;
  }
}
