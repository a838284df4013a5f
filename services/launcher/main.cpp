// magfloor-launch (./magfloor up): starts every service of an installation as local processes on this machine,
// prints where to look, and stops them all in reverse order on Ctrl-C or SIGTERM. If any service dies, the
// others are stopped too: a floor with a missing process is not left running. The services die with it, SIGKILL
// included (they ask the kernel for SIGTERM when it goes, common/service/runtime.cpp). It refuses a domain another
// launcher of this host runs, and removes what crashed Fast DDS processes left in /dev/shm before it starts.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "common/config/domain_environment.hpp"
#include "common/config/loader.hpp"
#include "common/launch/domain_lock.hpp"
#include "common/launch/launch_plan.hpp"
#include "common/launch/realtime_cores.hpp"
#include "common/launch/spawn.hpp"
#include "common/launch/stale_shm.hpp"
#include "common/realtime/thread_policy.hpp"

namespace {

volatile sig_atomic_t g_stop_signal = 0;
void on_signal(int sig) { g_stop_signal = sig; }

std::string own_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? "." : exe.parent_path().string();
}

struct Running {
  mf::launch::ProcessSpec spec;
  pid_t pid;
};

constexpr std::chrono::milliseconds kSecureStartSpacing{300};

}  // namespace

int main(int argc, char** argv) {
  std::string installation = "prototype64-camera";
  std::string config_file;
  std::string root;
  std::string bin_dir = own_dir();
  std::string log_level = "info";
  std::optional<uint32_t> domain;
  std::string security_dir;
  CLI::App app{"Start a MagFloor installation locally, on the simulated plant"};
  app.add_option("--installation", installation, "installation name in deploy/config/")->capture_default_str();
  app.add_option("--config", config_file, "installation file (overrides --installation)");
  app.add_option("--domain", domain, "DDS domain id (overrides $MAGFLOOR_DOMAIN, which overrides the installation's)");
  app.add_option("--log-level", log_level, "log level of every service")->capture_default_str();
  app.add_option("--root", root, "MagFloor source tree (for deploy/config)");
  app.add_option("--bin-dir", bin_dir, "where the service executables are")->capture_default_str();
  app.add_option("--security-dir", security_dir,
                 "DDS Security on, with the directory ./magfloor certs init made (every service's --security-dir)");
  CLI11_PARSE(app, argc, argv);

  mf::config::Installation inst;
  try {
    if (config_file.empty()) {
      auto dirs = mf::config::default_config_dirs();
      if (!root.empty()) dirs.insert(dirs.begin(), std::filesystem::path(root) / "deploy" / "config");
      config_file = std::filesystem::absolute(mf::config::find_installation(installation, dirs)).string();
    }
    inst = mf::config::load_installation_file(config_file);
  } catch (const mf::config::ConfigError& e) {
    std::fprintf(stderr, "magfloor up: configuration refused, nothing started: %s\n", e.what());
    return 2;
  }
  if (!domain) domain = mf::config::domain_from_environment();
  const uint32_t domain_id = domain.value_or(inst.network().domain_id());
  if (!security_dir.empty()) security_dir = std::filesystem::absolute(security_dir).string();
  const bool secure = !security_dir.empty() || inst.network().security().enabled();
  const auto plan = mf::launch::launch_plan(inst, {config_file, domain_id, log_level, security_dir});
  auto lock = mf::launch::DomainLock::acquire(domain_id, {getpid(), inst.name(), config_file});
  if (!lock) {
    const auto owner = mf::launch::DomainLock::owner(domain_id);
    std::fprintf(stderr,
                 "magfloor up: DDS domain %u is in use on this host by installation %s (magfloor up, pid %d, %s); "
                 "stop it first (Ctrl-C in its terminal, or kill %d) or choose another --domain\n",
                 domain_id, owner ? owner->installation.c_str() : "?", owner ? owner->pid : 0,
                 owner ? owner->config_file.c_str() : "?", owner ? owner->pid : 0);
    return 2;
  }
  if (const auto cleaned = mf::launch::clean_stale_shared_memory(); cleaned.ports_removed + cleaned.segments_removed > 0)
    std::printf("removed %d shared-memory ports and %d segments that crashed DDS processes left in /dev/shm\n",
                cleaned.ports_removed, cleaned.segments_removed);
  // The services die with this process (PR_SET_PDEATHSIG, common/service/runtime.cpp).
  setenv("MAGFLOOR_LAUNCHER_PID", std::to_string(getpid()).c_str(), 1);
  const auto cores = mf::launch::local_realtime_cores(inst, mf::realtime::affinity_of(0), std::getenv("MAGFLOOR_RT_CPUS"));
  setenv("MAGFLOOR_RT_CPUS", cores.cpus.c_str(), 1);

  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  std::vector<Running> running;
  std::vector<std::string> not_built;
  for (const auto& spec : plan) {
    const std::string exe = bin_dir + "/" + spec.executable;
    if (access(exe.c_str(), X_OK) != 0) {
      not_built.push_back(spec.instance);
      continue;
    }
    std::vector<std::string> args{exe};
    args.insert(args.end(), spec.args.begin(), spec.args.end());
    // With DDS Security, services started together left an endpoint pair of two of them unmatched for good, 3 starts
    // in 21 (Fast DDS 2.9.1; the controller's pose reader and fusion's writer, say: each discovered the other, and
    // the pair never got past its crypto-token exchange). A third of a second between starts: 0 in 20.
    if (secure && !running.empty()) std::this_thread::sleep_for(kSecureStartSpacing);
    try {
      running.push_back({spec, mf::launch::spawn_process(args, {"", true})});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "magfloor up: %s\n", e.what());
      g_stop_signal = SIGTERM;
      break;
    }
  }

  std::printf("MagFloor %s up on DDS domain %u (%s)%s\n", inst.name().c_str(), domain_id, config_file.c_str(),
              security_dir.empty() ? "" : (", DDS Security with " + security_dir).c_str());
  std::printf("  loops on CPU %s (%s)\n", cores.cpus.c_str(), cores.why.c_str());
  for (const auto& r : running) std::printf("  %-16s pid %d\n", r.spec.instance.c_str(), r.pid);
  if (!not_built.empty()) {
    std::string list;
    for (const auto& n : not_built) list += (list.empty() ? "" : ", ") + n;
    std::printf("  not part of this build yet: %s\n", list.c_str());
  }
  std::printf("look:  ./magfloor ctl status --watch     events: ./magfloor ctl events --follow\n");
  std::printf("stop:  Ctrl-C (or SIGTERM to pid %d)\n", getpid());
  std::fflush(stdout);

  int exit_code = 0;
  while (!g_stop_signal) {
    for (auto it = running.begin(); it != running.end(); ++it) {
      if (auto status = mf::launch::wait_for_exit(it->pid, std::chrono::milliseconds(0))) {
        std::fprintf(stderr, "magfloor up: %s (pid %d) %s; stopping the others\n", it->spec.instance.c_str(), it->pid,
                     mf::launch::describe_exit(*status).c_str());
        running.erase(it);
        exit_code = 1;
        g_stop_signal = SIGTERM;
        break;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }

  std::printf("stopping %zu services\n", running.size());
  std::fflush(stdout);
  for (auto it = running.rbegin(); it != running.rend(); ++it) {
    const int status = mf::launch::stop_process(it->pid, std::chrono::milliseconds(5000));
    const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!clean) {
      std::fprintf(stderr, "magfloor up: %s %s\n", it->spec.instance.c_str(), mf::launch::describe_exit(status).c_str());
      exit_code = 1;
    }
  }
  std::printf("all stopped\n");
  return exit_code;
}
