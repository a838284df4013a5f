#pragma once
// The skeleton every MagFloor service runs in: command line (--installation/--config, --log-level, --domain, ...),
// a validated installation, spdlog, one DDS participant, mf/events, its lifecycle on mf/service/state, answers to
// mf/command, and a clean stop on SIGINT/SIGTERM. Exceptions only at start-up: a bad config or DDS set-up exits
// non-zero before anything runs.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "command.h"
#include "common/config/loader.hpp"
#include "common/dds/event_publisher.hpp"
#include "common/dds/participant.hpp"
#include "common/realtime/loop_stats.hpp"

namespace mf::service {

enum class Lifecycle { kConfigured, kActive, kFault, kStopping };

struct CommandResult {
  bool accepted = false;
  std::string message;
};

struct ServiceOptions {
  std::string installation = "prototype64-camera";
  std::string config_file;        // overrides installation
  std::string log_level = "info";
  std::optional<uint32_t> domain;  // overrides network.domain_id
  std::string qos_file;
  std::string dds_profile;        // overrides network.participant_profile
  std::string discovery_server;   // overrides network.discovery_server
  std::string instance;           // defaults to the service name
  std::string security_dir;       // DDS Security on with this directory (overrides network.security)
};

class Runtime;
// A per-mover service's body: the mover `mover_id` of the installation found (its index), or exit 2 with the reason
// logged. Runs `body(index)` otherwise.
int with_mover(Runtime& rt, int mover_id, const std::function<int(int)>& body);

class Runtime {
 public:
  // Runs `body` inside a fully set-up runtime and returns the process exit code. `add_options` adds the
  // service's own options. Exit codes: 0 clean stop, 1 runtime failure, 2 bad command line or configuration.
  static int main(int argc, char** argv, const std::string& service_name,
                  const std::function<void(CLI::App&)>& add_options, const std::function<int(Runtime&)>& body);

  const std::string& service() const { return service_; }
  const std::string& instance() const { return instance_; }
  const mf::config::Installation& installation() const { return installation_; }
  const std::string& config_file() const { return config_file_; }
  mf::dds::Participant& participant() { return *participant_; }
  mf::dds::EventPublisher& events() { return *events_; }

  void set_state(Lifecycle state, const std::string& detail);
  Lifecycle state() const { return state_; }

  // Handles commands addressed to this service's role (or "*") other than ping. Called on the command thread.
  void on_command(std::function<CommandResult(const mf::msg::Command&)> handler);

  // The stats of one of this service's real-time loops, owned by the runtime (they outlive the service) and
  // reported on mf/service/loop once a second. Call before the loop starts.
  mf::realtime::LoopStats& loop_stats(const std::string& loop, double period_s);

  bool stop_requested() const { return stop_.load(); }
  // Sleeps until stop is requested or the timeout passes; true if stop was requested.
  bool wait_for_stop(std::chrono::milliseconds timeout);
  void request_stop();

  ~Runtime();

  struct Impl;  // runtime.cpp's

 private:
  Runtime() = default;
  std::unique_ptr<Impl> impl_;
  std::string service_;
  std::string instance_;
  std::string config_file_;
  mf::config::Installation installation_;
  std::unique_ptr<mf::dds::Participant> participant_;
  std::unique_ptr<mf::dds::EventPublisher> events_;
  std::atomic<bool> stop_{false};
  Lifecycle state_ = Lifecycle::kConfigured;
  bool threads_placed_ = false;
};

// main() of a per-mover service (one process per mover, `--mover ID`): `Service(rt, mover_index).run()`.
template <class Service>
int main_per_mover(int argc, char** argv, const std::string& service_name) {
  int mover = 0;
  return Runtime::main(
      argc, argv, service_name, [&](CLI::App& app) { app.add_option("--mover", mover, "mover id")->capture_default_str(); },
      [&](Runtime& rt) {
        return with_mover(rt, mover, [&](int index) {
          Service service(rt, index);
          return service.run();
        });
      });
}

}  // namespace mf::service
