// magfloorctl (./magfloor ctl): the command-line client over DDS.
//   status [--json] [--watch]   one line per mover and per section
//   services                    the services that answer, with their state
//   events [--follow]           the event log (the last 256 are kept by every writer)
//   ping                        every service answers; exit 1 if none does
//   goal | shape | record | play | learn | stop   the planner of --mover (see --help)
// Commands that get no answer within --timeout say so and exit 1.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "coilsPubSubTypes.h"
#include "commandPubSubTypes.h"
#include "common/config/domain_environment.hpp"
#include "common/config/loader.hpp"
#include "common/config/parameters.hpp"
#include "common/launch/launch_plan.hpp"
#include "common/dds/clock.hpp"
#include "common/dds/command_client.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/service/fastdds_log.hpp"
#include "common/planner/arguments.hpp"
#include "common/status/event_log.hpp"
#include "common/translate/events.hpp"
#include "referencePubSubTypes.h"
#include "common/translate/status.hpp"
#include "controllerPubSubTypes.h"
#include "posePubSubTypes.h"
#include "systemPubSubTypes.h"

namespace {

using namespace std::chrono_literals;
namespace fdds = eprosima::fastdds::dds;

struct Options {
  std::vector<std::string> words;   // arguments of goal, shape, play, record, learn
  int mover = 0;
  int iterations = 1;
  std::string out_file;
  std::string installation = "prototype64-camera";
  std::string config_file;
  std::optional<uint32_t> domain;
  double timeout_s = 3.0;
  bool json = false;
  bool watch = false;
  bool follow = false;
  bool detach = false;
  std::string severity = "info";
};

// The installation file --config names, else the one --installation names in the config directories.
std::string installation_file(const Options& o) {
  return o.config_file.empty() ? mf::config::find_installation(o.installation, mf::config::default_config_dirs()).string()
                               : o.config_file;
}

uint32_t resolve_domain(const Options& o) {
  if (o.domain) return *o.domain;
  if (const auto env = mf::config::domain_from_environment()) return *env;
  const auto file = installation_file(o);
  return mf::config::load_installation_file(file).network().domain_id();
}

// Ctrl-C ends --watch and --follow through the destructors: the participant leaves the domain, and the services
// drop it at once instead of at its lease's end.
volatile sig_atomic_t g_interrupted = 0;
void on_interrupt(int) { g_interrupted = 1; }
void stop_on_interrupt() {
  signal(SIGINT, on_interrupt);
  signal(SIGTERM, on_interrupt);
}

std::unique_ptr<mf::dds::Participant> make_participant(uint32_t domain) {
  mf::dds::ParticipantOptions p;
  p.domain_id = domain;
  p.name = "magfloorctl/" + std::to_string(getpid());
  p.tool = true;  // shares no memory with the services (participant.hpp)
  mf::dds::use_tool_identity(p, "magfloorctl");
  if (const char* profile = std::getenv("MAGFLOOR_DDS_PROFILE"); profile && *profile) p.profile = profile;
  if (const char* server = std::getenv("MAGFLOOR_DISCOVERY_SERVER"); server && *server) p.discovery_server = server;
  return std::make_unique<mf::dds::Participant>(p);
}

std::chrono::milliseconds timeout_of(const Options& o) {
  return std::chrono::milliseconds(static_cast<int64_t>(o.timeout_s * 1000));
}

// `seen`: how many of the services addressed were discovered (matched the command topic) all the same.
int no_answer(uint32_t domain, const Options& o, int seen = 0) {
  if (seen > 0)
    std::fprintf(stderr, "magfloorctl: %d MagFloor service%s discovered on DDS domain %u, none answered within %.1f s "
                 "(busy, or its command thread is stuck: ./magfloor spy participants, ctl events)\n",
                 seen, seen == 1 ? "" : "s", domain, o.timeout_s);
  else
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
        feedback(p, mf::dds::kCoilFeedbackTopic),
        planners(p, mf::dds::kPlannerStateTopic) {}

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
    mf::msg::PlannerState ps;
    while (planners.take(ps)) mf::translate::apply(ps, s);
  }

  mf::dds::Reader<mf::msg::InstallationInfoPubSubType> installation;
  mf::dds::Reader<mf::msg::ServiceStatePubSubType> services;
  mf::dds::Reader<mf::msg::MoverPosePubSubType> poses;
  mf::dds::Reader<mf::msg::ControllerStatusPubSubType> controllers;
  mf::dds::Reader<mf::msg::CoilFeedbackPubSubType> feedback;
  mf::dds::Reader<mf::msg::PlannerStatePubSubType> planners;
  std::map<fdds::InstanceHandle_t, std::string> names;
};

// The service instances the running installation is made of (its launch plan), by the name the supervisor
// announced; empty when this host has no such installation file.
std::vector<std::string> expected_services(const mf::status::SystemStatus& s) {
  std::vector<std::string> names;
  try {
    const auto file = mf::config::find_installation(s.installation->name, mf::config::default_config_dirs());
    for (const auto& p : mf::launch::launch_plan(mf::config::load_installation_file(file.string()), {}))
      names.push_back(p.instance);
  } catch (const std::exception&) {
  }
  return names;
}

// Instances of `expected` not (yet) heard from.
std::vector<std::string> missing_services(const mf::status::SystemStatus& s, const std::vector<std::string>& expected) {
  std::vector<std::string> missing;
  for (const auto& name : expected)
    if (std::none_of(s.services.begin(), s.services.end(), [&](const auto& svc) { return svc.instance == name; }))
      missing.push_back(name);
  return missing;
}

// Waits for the supervisor's installation sample, then until every service of its launch plan has said its state
// and every mover and section reported, up to the timeout: a healthy stack is complete in well under a second,
// and on a loaded host a late state is waited for rather than reported missing. Who is still missing is in
// `missing`.
bool collect(StatusReaders& r, mf::status::SystemStatus& s, std::chrono::milliseconds timeout,
             std::vector<std::string>* missing = nullptr) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!s.installation && std::chrono::steady_clock::now() < until) {
    r.installation.wait_for_data(50ms);
    r.drain(s);
  }
  if (!s.installation) return false;
  const auto expected = expected_services(s);
  // A planner's state is transient local and comes when its reader matches, which may be after the others'.
  const bool planners = std::any_of(expected.begin(), expected.end(), [](const auto& n) { return n.rfind("planner/", 0) == 0; });
  const auto complete = [&] {
    bool movers = static_cast<int>(s.movers.size()) >= s.installation->movers &&
                  std::all_of(s.movers.begin(), s.movers.end(), [&](const auto& m) {
                    return m.second.has_controller && (!planners || m.second.has_planner);
                  });
    return movers && static_cast<int>(s.sections.size()) >= s.installation->sections && missing_services(s, expected).empty();
  };
  while (!complete() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(20ms);
    r.drain(s);
  }
  if (missing) *missing = missing_services(s, expected);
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
  std::vector<std::string> missing;
  if (!collect(readers, status, timeout_of(o), &missing)) return no_answer(domain, o);
  if (!o.watch) {
    if (o.json) {
      auto j = mf::status::render_json(status);
      j["missing"] = missing;  // launch-plan services that said no state within the timeout
      std::printf("%s\n", j.dump().c_str());
      return 0;
    }
    print_status(status, o);
    if (!missing.empty())
      std::printf("missing: %s (no state from them within %.1f s)\n", fmt::format("{}", fmt::join(missing, ", ")).c_str(),
                  o.timeout_s);
    return 0;
  }
  stop_on_interrupt();
  while (!g_interrupted) {
    if (!o.json) std::printf("\033[H\033[2J");
    print_status(status, o);
    std::this_thread::sleep_for(500ms);
    readers.drain(status);
  }
  return 0;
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

void print_event(const Options& o, const mf::status::LoggedEvent& l) {
  const auto& r = l.event;
  const std::string folded = l.folded > 1 ? fmt::format(" (+{} like it that second)", l.folded - 1) : "";
  if (o.json) {
    std::printf("%s\n", nlohmann::json{{"time_ns", r.measured_ns}, {"source", l.source},
                                       {"severity", mf::translate::severity_name(r.severity)},
                                       {"kind", mf::translate::kind_name(r.kind)}, {"topic", r.topic},
                                       {"mover_id", r.mover_id}, {"section_id", r.section_id},
                                       {"count", r.count}, {"folded", l.folded}, {"text", r.text}}
                            .dump()
                            .c_str());
  } else {
    std::printf("%s %-7s %-16s %-15s %s%s\n", clock_text(r.measured_ns).c_str(), mf::translate::severity_name(r.severity),
                l.source.c_str(), mf::translate::kind_name(r.kind), r.text.c_str(), folded.c_str());
  }
}

// The window's events in time order, or with --follow each as it comes (common/status/event_log.hpp).
int cmd_events(const Options& o, uint32_t domain) {
  const auto min = mf::status::parse_severity(o.severity);
  if (!min) {
    std::fprintf(stderr, "magfloorctl: --severity is info, warning, error or shutoff, not '%s'\n", o.severity.c_str());
    return 2;
  }
  auto participant = make_participant(domain);
  mf::dds::Reader<mf::msg::EventPubSubType> events(*participant, mf::dds::kEventsTopic);
  const auto until = std::chrono::steady_clock::now() + timeout_of(o);
  bool any = false;
  std::vector<mf::status::LoggedEvent> window;
  mf::status::FollowFilter follow(*min);
  const auto started = std::chrono::steady_clock::now();
  if (o.follow) {
    stop_on_interrupt();
    // A healthy floor may have nothing to report for a long time: say that it listens.
    std::printf("following the events of DDS domain %u (Ctrl-C to stop)\n", domain);
    std::fflush(stdout);
  }
  while (!g_interrupted && (o.follow || std::chrono::steady_clock::now() < until)) {
    events.wait_for_data(100ms);
    mf::msg::Event e;
    while (events.take(e)) {
      any = true;
      mf::status::LoggedEvent l{e.source().to_string(), mf::translate::from_msg(e), 1};
      if (!o.follow) {
        window.push_back(std::move(l));
      } else if (follow.show(l)) {
        print_event(o, l);
        std::fflush(stdout);
      }
    }
  }
  for (const auto& l : mf::status::arrange(std::move(window), *min)) print_event(o, l);
  const double listened_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (!any) std::fprintf(stderr, "magfloorctl: no events on DDS domain %u within %.1f s\n", domain, listened_s);
  return 0;
}

// Sends one command and prints each answer; exit 0 if `expected` services accepted it, 1 if any refused or fewer
// answered within the timeout.
int send_command(const Options& o, uint32_t domain, const std::string& service, int section, int expected,
                 mf::msg::CommandKind kind, const mf::planner::Vector6& values, const std::array<bool, 6>& mask,
                 const std::string& text) {
  auto participant = make_participant(domain);
  mf::dds::CommandClient client(*participant);
  mf::dds::CommandRequest r;
  r.target_service = service;
  r.mover_id = service == "planner" || service == "controller" ? o.mover : -1;
  r.section_id = section;
  r.kind = kind;
  for (int a = 0; a < 6; ++a) {
    r.values[a] = values[a];
    r.axis_mask[a] = mask[a];
  }
  r.text = text;
  const auto answers = client.send(r, expected, std::chrono::duration_cast<std::chrono::milliseconds>(timeout_of(o)));
  if (answers.empty()) return no_answer(domain, o, client.matched_services());
  int refused = 0;
  for (const auto& a : answers) {
    refused += !a.accepted;
    std::printf("%s: %s %s\n", a.responder.c_str(), a.accepted ? "accepted," : "refused:", a.message.c_str());
  }
  std::fflush(stdout);
  if (static_cast<int>(answers.size()) < expected) {
    std::fprintf(stderr, "magfloorctl: %zu of %d %s services answered on DDS domain %u within %.1f s\n", answers.size(),
                 expected, service.c_str(), domain, o.timeout_s);
    return 1;
  }
  return refused ? 1 : 0;
}

int send_to_planner(const Options& o, uint32_t domain, mf::msg::CommandKind kind, const mf::planner::Vector6& values,
                    const std::array<bool, 6>& mask, const std::string& text) {
  return send_command(o, domain, "planner", -1, 1, kind, values, mask, text);
}

// One answer from each amplifier addressed: the given section, or every section of the installation.
int send_to_amplifiers(const Options& o, uint32_t domain, int section, mf::msg::CommandKind kind, const std::string& text) {
  int expected = 1;
  if (section < 0) {
    const auto file = installation_file(o);
    expected = mf::config::load_installation_file(file).stator().sections_size();
  }
  return send_command(o, domain, "amplifier", section, expected, kind, mf::planner::Vector6::Zero(), {}, text);
}

// Every mover of the installation set down by its controller (CMD_LAND), before a command that de-energises
// sections: the amplifiers refuse those while they carry a mover (common/drive/command_guard.hpp).
int land_movers(const Options& o, uint32_t domain) {
  Options all = o;
  all.mover = -1;
  all.timeout_s = std::max(o.timeout_s, 12.0);
  const auto file = installation_file(o);
  const int movers = mf::config::load_installation_file(file).movers_size();
  return send_command(all, domain, "controller", -1, movers, mf::msg::CMD_LAND, mf::planner::Vector6::Zero(), {}, "");
}

// After any shut-off, one command: every section's drive faults reset, the controller's latch reset, the drives
// on, levitate; each step printed, the first that fails named (and the steps left undone).
int cmd_recover(const Options& o, uint32_t domain) {
  const auto zero = mf::planner::Vector6::Zero();
  const std::vector<std::pair<const char*, std::function<int()>>> steps{
      {"reset every section's drive faults",
       [&] { return send_to_amplifiers(o, domain, -1, mf::msg::CMD_RESET, ""); }},
      {"reset the controller's shut-off", [&] { return send_command(o, domain, "controller", -1, 1, mf::msg::CMD_RESET, zero, {}, ""); }},
      {"drives on", [&] { return send_command(o, domain, "controller", -1, 1, mf::msg::CMD_DRIVER_ENABLE, zero, {}, ""); }},
      {"levitate", [&] { return send_command(o, domain, "controller", -1, 1, mf::msg::CMD_CONTROL_ENABLE, zero, {}, ""); }},
  };
  for (size_t i = 0; i < steps.size(); ++i) {
    std::printf("recover %zu/%zu: %s\n", i + 1, steps.size(), steps[i].first);
    std::fflush(stdout);
    if (const int code = steps[i].second(); code != 0) {
      std::fprintf(stderr, "magfloorctl: recover stopped at step %zu (%s); ctl status and ctl events say why\n", i + 1,
                   steps[i].first);
      return code;
    }
  }
  return 0;
}

std::string absolute(const std::string& file) { return std::filesystem::absolute(file).string(); }

int cmd_goal(const Options& o, uint32_t domain) {
  mf::planner::GoalArgs g;
  if (auto r = mf::planner::parse_goal(o.words, g); !r.ok) {
    std::fprintf(stderr, "magfloorctl: %s\n", r.error.c_str());
    return 2;
  }
  return send_to_planner(o, domain, mf::msg::CMD_GOAL, g.target, g.mask, "");
}

int cmd_shape(const Options& o, uint32_t domain, bool record) {
  std::vector<std::string> shape_words = o.words;
  std::string prefix;
  if (record) {
    if (shape_words.size() < 2) {
      std::fprintf(stderr, "magfloorctl: record FILE SHAPE ARGS...\n");
      return 2;
    }
    prefix = absolute(shape_words.front()) + " ";
    shape_words.erase(shape_words.begin());
  }
  mf::planner::ShapeRequest shape;
  if (auto r = mf::planner::parse_shape(shape_words, shape); !r.ok) {
    std::fprintf(stderr, "magfloorctl: %s\n", r.error.c_str());
    return 2;
  }
  return send_to_planner(o, domain, record ? mf::msg::CMD_RECORD : mf::msg::CMD_SHAPE, mf::planner::Vector6::Zero(), {},
                         prefix + mf::planner::join_words(shape_words));
}

// After `learn` was accepted: each learning run as the planner reports it (mf/planner/state), until learning ends
// or Ctrl-C (which leaves it learning).
int follow_learning(const Options& o, uint32_t domain) {
  auto participant = make_participant(domain);
  mf::dds::Reader<mf::msg::PlannerStatePubSubType> states(*participant, mf::dds::kPlannerStateTopic);
  stop_on_interrupt();
  uint32_t shown_iteration = 0;
  bool started = false;
  std::string shown_detail;
  while (!g_interrupted) {
    states.wait_for_data(200ms);
    mf::msg::PlannerState s;
    while (states.take(s)) {
      if (s.mover_id() != o.mover && o.mover >= 0) continue;
      const bool learning = s.iterations_total() > 0 && s.mode() != mf::msg::PLANNER_IDLE;
      if (learning) started = true;
      if (learning && (s.iteration() != shown_iteration || s.detail().to_string() != shown_detail)) {
        shown_iteration = s.iteration();
        shown_detail = s.detail().to_string();
        const auto& e = s.last_mean_abs_error();
        std::printf("learning run %u of %u%s  %s\n", s.iteration(), s.iterations_total(),
                    s.iteration() > 1 ? fmt::format(": last run's mean |error| x {:.3f} y {:.3f} z {:.3f} mm", e[0] * 1e3,
                                                    e[1] * 1e3, e[2] * 1e3).c_str() : "",
                    shown_detail.c_str());
        std::fflush(stdout);
      }
      if (started && !learning) {
        std::printf("learning ended: %s\n", s.detail().c_str());
        return 0;
      }
    }
  }
  std::printf("(still learning; ctl status shows its run)\n");
  return 0;
}

int cmd_play(const Options& o, uint32_t domain, bool learn) {
  if (o.words.size() != 1) {
    std::fprintf(stderr, "magfloorctl: name one trajectory file\n");
    return 2;
  }
  mf::planner::Vector6 values = mf::planner::Vector6::Zero();
  values[0] = o.iterations;
  std::string text = absolute(o.words[0]);
  if (learn && !o.out_file.empty()) text += " " + absolute(o.out_file);
  const int sent = send_to_planner(o, domain, learn ? mf::msg::CMD_LEARN : mf::msg::CMD_PLAY, values, {}, text);
  if (sent != 0 || !learn || o.detach) return sent;
  return follow_learning(o, domain);
}

int cmd_ping(const Options& o, uint32_t domain) {
  auto participant = make_participant(domain);
  mf::dds::Writer<mf::msg::CommandPubSubType> commands(*participant, mf::dds::kCommandTopic);
  mf::dds::Reader<mf::msg::CommandReplyPubSubType> replies(*participant, mf::dds::kCommandReplyTopic);
  // Reliable, volatile: wait until every service that announced itself has its command reader matched.
  StatusReaders readers(*participant);
  mf::status::SystemStatus status;
  if (!collect(readers, status, timeout_of(o))) return no_answer(domain, o);
  const auto until = std::chrono::steady_clock::now() + timeout_of(o);
  commands.wait_for_readers(static_cast<int>(std::max<size_t>(1, status.services.size())), timeout_of(o));
  std::this_thread::sleep_for(100ms);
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
  app.add_option("--domain", o.domain, "DDS domain id (overrides $MAGFLOOR_DOMAIN, which overrides the installation's)");
  app.add_option("--timeout", o.timeout_s, "seconds to wait for an answer")->capture_default_str();
  auto* status = app.add_subcommand("status", "one line per mover and per section");
  status->add_flag("--json", o.json, "print JSON");
  status->add_flag("--watch", o.watch, "refresh twice a second");
  auto* services = app.add_subcommand("services", "the services that answer");
  services->add_flag("--json", o.json, "print JSON");
  auto* events = app.add_subcommand("events", "the event log");
  events->add_flag("--follow", o.follow, "keep printing new events");
  events->add_flag("--json", o.json, "one JSON object per line");
  events->add_option("--severity", o.severity, "the least severe shown: info, warning, error or shutoff")
      ->capture_default_str();
  app.add_subcommand("ping", "every service answers");
  app.add_option("--mover", o.mover, "mover id for planner commands")->capture_default_str();
  auto* goal = app.add_subcommand("goal", "move to a goal: x=10mm y=-5mm z=6mm roll=0.1deg pitch=0deg yaw=90deg");
  goal->add_option("axes", o.words, "axis=value with its unit")->required();
  auto* shape = app.add_subcommand("shape", "run a shape: circle r=.. | ellipse rx=.. ry=.. | figure8 rx=.. ry=.. | "
                                            "rectangle w=.. h=.. | square side=..; v=.. a=.. loops=..");
  shape->add_option("args", o.words, "shape and its arguments")->required();
  auto* record = app.add_subcommand("record", "run a shape and record its reference: record FILE SHAPE ARGS...");
  record->add_option("args", o.words, "file, shape and its arguments")->required();
  auto* play = app.add_subcommand("play", "play a trajectory file (docs/trajectory-format.md)");
  play->add_option("file", o.words, "trajectory file")->required();
  auto* learn = app.add_subcommand("learn", "play a trajectory repeatedly, learning its feed-forward by ILC");
  learn->add_option("file", o.words, "trajectory file")->required();
  learn->add_option("--iterations", o.iterations, "runs")->capture_default_str();
  learn->add_option("--out", o.out_file, "where to save the learned trajectory (default: the file itself)");
  learn->add_flag("--detach", o.detach, "return once accepted instead of following each run");
  auto* stop = app.add_subcommand("stop", "stop what the planner runs: decelerate to rest");
  int section = -1;
  std::string drives_action;
  auto* drives = app.add_subcommand("drives", "the amplifiers' drives: drives on | off | reset [--section K]");
  drives->add_option("action", drives_action, "on, off or reset")->required()->check(CLI::IsMember({"on", "off", "reset"}));
  drives->add_option("--section", section, "one section (default: all)");
  bool land_first = false;
  drives->add_flag("--land", land_first, "set every levitating mover down first (off and reset are refused while a "
                                         "section carries one)");
  auto* selftest = app.add_subcommand("selftest", "the automated amplifier test of §3.4.1 [--section K] [--land]");
  selftest->add_option("--section", section, "one section (default: all)");
  selftest->add_flag("--land", land_first, "set every levitating mover down first (refused while a section carries one)");
  auto* land = app.add_subcommand("land", "set the mover of --mover down gently (z lowered until it rests), then 0 A; "
                                          "the drives stay on");
  auto* simfault = app.add_subcommand("simfault", "inject a drive fault into the simulation: simfault --section K DRIVE KIND");
  simfault->add_option("--section", section, "section")->required();
  simfault->add_option("args", o.words, "drive number and fault: open-output1, open-output2, swapped-outputs, "
                                       "never-enables, lost-communication")->required();
  auto* enable = app.add_subcommand("enable", "the controller of --mover: enable the drives and levitate");
  auto* disable = app.add_subcommand("disable", "the controller of --mover: stop levitating (0 A), drives stay enabled");
  std::string ki_action;
  auto* ki = app.add_subcommand("ki", "the ki toggle: integrators of all axes but z on or off (§3.2)");
  ki->add_option("action", ki_action, "on or off")->required()->check(CLI::IsMember({"on", "off"}));
  auto* reset = app.add_subcommand("reset", "Auto Disable Reset: clear the controller's latched shut-off");
  auto* recover = app.add_subcommand("recover", "after a shut-off: reset drive faults and the shut-off, drives on, "
                                                "levitate (each step reported)");
  auto* sim = app.add_subcommand("sim", "inject a fault into the plant simulator: occlude on|off, block-laser HEAD on|off, "
                                        "force FX FY FZ [TX TY TZ], push VX VY VZ [WX WY WZ], place X Y [YAW]");
  sim->add_option("args", o.words, "fault and its values (SI)")->required();
  std::string parameter;
  double value = 0;
  auto* set = app.add_subcommand("set", "change a parameter of a running planner or controller: set "
                                        "planner.max_speed_m_per_s 0.5, set controller.gains.kp.x 9000 "
                                        "(SI, the unit is in the name; bounds as in the schema)");
  set->add_option("parameter", parameter, "path in the installation schema")->required();
  set->add_option("value", value, "new value, SI")->required();
  auto* get = app.add_subcommand("get", "a parameter's value, unit and bounds: get planner.max_speed_m_per_s (a running "
                                        "controller's or planner's; any other from the installation file)");
  get->add_option("parameter", parameter, "path in the installation schema")->required();
  CLI11_PARSE(app, argc, argv);

  uint32_t domain = 0;
  try {
    domain = resolve_domain(o);
  } catch (const mf::config::ConfigError& e) {
    std::fprintf(stderr, "magfloorctl: %s\n", e.what());
    return 2;
  }
  mf::service::route_fastdds_log_to_spdlog(false);
  try {
    if (*status) return cmd_status(o, domain);
    if (*services) return cmd_services(o, domain);
    if (*events) return cmd_events(o, domain);
    if (*goal) return cmd_goal(o, domain);
    if (*shape) return cmd_shape(o, domain, false);
    if (*record) return cmd_shape(o, domain, true);
    if (*play) return cmd_play(o, domain, false);
    if (*learn) return cmd_play(o, domain, true);
    if (*stop) return send_to_planner(o, domain, mf::msg::CMD_STOP, mf::planner::Vector6::Zero(), {}, "");
    if (land_first && (*drives || *selftest))
      if (const int landed = land_movers(o, domain); landed != 0) return landed;
    if (*land) {
      Options longer = o;
      longer.timeout_s = std::max(o.timeout_s, 12.0);
      return send_command(longer, domain, "controller", -1, 1, mf::msg::CMD_LAND, mf::planner::Vector6::Zero(), {}, "");
    }
    if (*drives) {
      const auto kind = drives_action == "on" ? mf::msg::CMD_DRIVER_ENABLE
                        : drives_action == "off" ? mf::msg::CMD_DRIVER_DISABLE
                                                 : mf::msg::CMD_RESET;
      return send_to_amplifiers(o, domain, section, kind, "");
    }
    if (*selftest) {
      Options longer = o;
      longer.timeout_s = std::max(o.timeout_s, 15.0);
      return send_to_amplifiers(longer, domain, section, mf::msg::CMD_SELF_TEST, "");
    }
    if (*simfault) return send_to_amplifiers(o, domain, section, mf::msg::CMD_SIM_FAULT, mf::planner::join_words(o.words));
    const auto zero = mf::planner::Vector6::Zero();
    if (*enable) {
      const int drives_status = send_command(o, domain, "controller", -1, 1, mf::msg::CMD_DRIVER_ENABLE, zero, {}, "");
      return drives_status ? drives_status : send_command(o, domain, "controller", -1, 1, mf::msg::CMD_CONTROL_ENABLE, zero, {}, "");
    }
    if (*disable) return send_command(o, domain, "controller", -1, 1, mf::msg::CMD_CONTROL_DISABLE, zero, {}, "");
    if (*ki) return send_command(o, domain, "controller", -1, 1, mf::msg::CMD_KI_TOGGLE, zero, {}, ki_action);
    if (*reset) return send_command(o, domain, "controller", -1, 1, mf::msg::CMD_RESET, zero, {}, "");
    if (*recover) return cmd_recover(o, domain);
    if (*sim) return send_command(o, domain, "sim", -1, 1, mf::msg::CMD_SIM_FAULT, zero, {}, mf::planner::join_words(o.words));
    if (*get) {
      if (parameter.rfind("controller.", 0) == 0)
        return send_command(o, domain, "controller", -1, 1, mf::msg::CMD_GET_PARAMETER, zero, {}, parameter);
      if (parameter.rfind("planner.", 0) == 0)
        return send_command(o, domain, "planner", -1, 1, mf::msg::CMD_GET_PARAMETER, zero, {}, parameter);
      const auto file = installation_file(o);
      std::string text;
      if (auto why = mf::config::get_parameter(mf::config::load_installation_file(file), parameter, text); !why.empty()) {
        std::fprintf(stderr, "magfloorctl: %s\n", why.c_str());
        return 2;
      }
      std::printf("%s (from %s)\n", text.c_str(), file.c_str());
      return 0;
    }
    if (*set) {
      mf::planner::Vector6 v = mf::planner::Vector6::Zero();
      v[0] = value;
      if (parameter.rfind("controller.", 0) == 0)
        return send_command(o, domain, "controller", -1, 1, mf::msg::CMD_SET_PARAMETER, v, {}, parameter);
      return send_to_planner(o, domain, mf::msg::CMD_SET_PARAMETER, v, {}, parameter);
    }
    return cmd_ping(o, domain);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "magfloorctl: %s\n", e.what());
    return 1;
  }
}
