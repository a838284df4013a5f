#include "common/service/runtime.hpp"

#include "common/dds/reply_cache.hpp"

#include "common/realtime/core_keep_awake.hpp"
#include "common/security/security_dir.hpp"
#include "common/realtime/memory_monitor_placement.hpp"
#include "common/realtime/shared_memory_prefault.hpp"
#include "common/realtime/spin_watch.hpp"
#include "common/realtime/thread_policy.hpp"

#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "commandPubSubTypes.h"
#include "common/dds/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/service/crash_report.hpp"
#include "common/service/fastdds_log.hpp"
#include "common/service/thread_dump.hpp"
#include "common/translate/text.hpp"
#include "systemPubSubTypes.h"

namespace mf::service {

namespace {

mf::msg::Lifecycle to_msg(Lifecycle s) {
  switch (s) {
    case Lifecycle::kConfigured: return mf::msg::LIFECYCLE_CONFIGURED;
    case Lifecycle::kActive: return mf::msg::LIFECYCLE_ACTIVE;
    case Lifecycle::kFault: return mf::msg::LIFECYCLE_FAULT;
    case Lifecycle::kStopping: return mf::msg::LIFECYCLE_STOPPING;
  }
  return mf::msg::LIFECYCLE_FAULT;
}

std::string hostname() {
  char buf[256] = {};
  gethostname(buf, sizeof(buf) - 1);
  return buf;
}

// Blocks SIGINT/SIGTERM in this and every later thread (DDS's included); one thread takes them with sigwait.
sigset_t block_stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  return set;
}

constexpr std::chrono::seconds kStopGrace{15};
// Services are active about 1 s after they start (a MagFloor's 16 at once): one that is not after this long says
// what each of its threads is doing (thread_dump.hpp), for a start-up that hangs.
constexpr std::chrono::seconds kSlowStart{10};
// How often the command thread checks the streams' deadlines (and reports new misses on mf/events) at least: the
// count is exact whenever it looks (StreamDeadline), the event comes this much later at most.
constexpr int kDeadlineCheckMs = 100;

// A service started by magfloor-launch (which names itself in MAGFLOOR_LAUNCHER_PID) dies with it, SIGKILL
// included: the kernel sends this process SIGTERM when the launcher goes. False if the launcher is already gone.
bool die_with_launcher() {
  const char* launcher = std::getenv("MAGFLOOR_LAUNCHER_PID");
  if (!launcher || !*launcher) return true;
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  return getppid() == static_cast<pid_t>(std::atoi(launcher));
}

// The stop signal, on the signal thread. Until the service leaves 'configured' it also watches the start-up.
int wait_for_stop_signal(const sigset_t& signals, const std::atomic<bool>& started, const std::string& instance) {
  const auto slow_at = std::chrono::steady_clock::now() + kSlowStart;
  while (!started.load()) {
    const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(slow_at - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      spdlog::error("{} is not active {} s after it started; what each of its threads is doing (a start-up that "
                    "hangs shows where):\n{}", instance, kSlowStart.count(), dump_threads());
      break;
    }
    const timespec wait{static_cast<time_t>(left.count() / 1'000'000'000), static_cast<long>(left.count() % 1'000'000'000)};
    if (const int sig = sigtimedwait(&signals, nullptr, &wait); sig > 0) return sig;
  }
  int sig = 0;
  sigwait(&signals, &sig);
  return sig;
}

bool is_for(const mf::msg::Command& c, const std::string& service) {
  return c.target_service() == "*" || c.target_service() == service;
}

}  // namespace

struct Runtime::Impl {
  std::mutex mutex;
  std::condition_variable cv;
  std::thread signal_thread;
  std::mutex exit_mutex;
  std::condition_variable exit_cv;
  bool exiting = false;  // the runtime is being destroyed: the signal thread ends
  std::atomic<bool> started{false};  // it left 'configured' (active, fault or stopping)
  std::thread command_thread;
  std::unique_ptr<mf::dds::Writer<mf::msg::ServiceStatePubSubType>> state_writer;
  std::unique_ptr<mf::dds::Reader<mf::msg::CommandPubSubType>> command_reader;
  std::unique_ptr<mf::dds::Writer<mf::msg::CommandReplyPubSubType>> reply_writer;
  std::function<CommandResult(const mf::msg::Command&)> handler;
  mf::msg::ServiceState state_msg;
  std::atomic<int64_t> table_due_ns{0};  // when the command thread logs the thread table, once
  bool table_logged = false;             // the service is active and its threads placed
  struct Loop {
    std::string name;
    double period_s;
    mf::realtime::LoopStats stats;
    mf::realtime::LoopStats::Counts last{};
  };
  std::mutex loops_mutex;
  std::vector<std::unique_ptr<Loop>> loops;
  std::unique_ptr<mf::dds::Writer<mf::msg::LoopReportPubSubType>> loop_writer;
  int64_t next_loop_report_ns = 0;
  mf::realtime::SharedMemoryPrefault shm_prefault;
  mf::realtime::CoreKeepAwake keep_awake;
  int64_t next_keep_awake_ns = 0;
  uint64_t keep_awake_steps_logged = 0;
  bool keep_awake_none_logged = false;
  int64_t next_steps_log_ns = 0;
  int64_t next_monitor_placement_ns = 0;
  mf::realtime::SpinWatch spin_watch;
  bool monitor_refusal_logged = false;
  int64_t next_prefault_ns = 0;
  bool prefault_logged = false;
};

namespace {

int64_t resident_kb() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// Once a second, on the command thread: the shared-memory segments of peers that came since, faulted in whole
// (common/realtime/shared_memory_prefault.hpp), so that resident memory does not creep up for hours.
void prefault_shared_memory(Runtime::Impl& impl) {
  const int64_t now = mf::dds::monotonic_ns();
  if (now < impl.next_prefault_ns) return;
  impl.next_prefault_ns = now + 1'000'000'000;
  const auto r = impl.shm_prefault.run();
  if (r.failed && !impl.prefault_logged)
    spdlog::warn("shared memory: {} segments could not be faulted in (madvise MADV_POPULATE_READ, Linux 5.14): they "
                 "fault in as they are used", r.failed);
  else if (r.mappings && !impl.prefault_logged)
    spdlog::info("shared memory: {} segments faulted in ({:.1f} MB), and each new peer's as it comes", r.mappings,
                 static_cast<double>(r.bytes) / (1 << 20));
  impl.prefault_logged = impl.prefault_logged || r.failed || r.mappings;
}

// Once a second, the real-time cores that no process keeps awake yet (common/realtime/core_keep_awake.hpp).
void keep_cores_awake(Runtime::Impl& impl) {
  const int64_t now = mf::dds::monotonic_ns();
  // Only once the service is up and its threads placed (the table logged): nothing of its start-up beside it.
  if (now < impl.next_keep_awake_ns || !impl.table_logged) return;
  impl.next_keep_awake_ns = now + 1'000'000'000;
  auto& policy = mf::realtime::ThreadPolicy::instance();
  if (!mf::realtime::CoreKeepAwake::enabled_by_environment() || !policy.realtime_permitted()) return;
  const int host_cpus = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  const auto cores = mf::realtime::cores_to_keep_awake(policy.realtime_cpus(), host_cpus);
  if (cores.empty() && !impl.keep_awake_none_logged) {
    spdlog::info("no keep-awake spinner: the real-time cores are every CPU of this host "
                 "(common/realtime/core_keep_awake.hpp)");
    impl.keep_awake_none_logged = true;
  }
  for (int cpu : impl.keep_awake.poll(cores))
    spdlog::info("keeping CPU {} from halting: a SCHED_IDLE spinner takes its idle time (MAGFLOOR_KEEP_AWAKE=off stops it)", cpu);
  // At most once a minute: a busy normal process beside the loops makes it step aside every other second.
  if (const uint64_t n = impl.keep_awake.steps_aside(); n > impl.keep_awake_steps_logged && now >= impl.next_steps_log_ns) {
    spdlog::info("a real-time core was busy 95 % of half a second ({} times so far; its loops, or normal threads "
                 "beside them): its keep-awake spinner stepped aside for 1 s, leaving the kernel's fair server nothing "
                 "to run ahead of the loops", n);
    impl.keep_awake_steps_logged = n;
    impl.next_steps_log_ns = now + 60'000'000'000;
  }
}

// Every SpinWatch window (a quarter of a second), from the start: a DDS transport thread that spins (common/realtime/spin_watch.hpp) is put to
// SCHED_IDLE, where it runs only when its CPU has nothing else to run, and said as an error. The other transport
// threads of every service on the host get their CPU back (measured: `ctl ping` unanswered beside the spin before,
// answered after; transport_spin_test); what comes on that thread's port is lost.
void stop_spinning_transport(Runtime& rt, Runtime::Impl& impl) {
  const int64_t now = mf::dds::monotonic_ns();
  if (!impl.spin_watch.due(now)) return;  // /proc read only when a window closes
  std::vector<mf::realtime::ThreadUsage> usage;
  for (const pid_t tid : mf::realtime::ThreadPolicy::instance().threads_of(mf::realtime::ThreadClass::kTransport)) {
    mf::realtime::ThreadUsage u;
    if (mf::realtime::read_thread_usage(tid, u)) usage.push_back(u);
  }
  for (const auto& spin : impl.spin_watch.update(now, usage)) {
    sched_param idle{};
    const bool moved = sched_setscheduler(spin.tid, SCHED_IDLE, &idle) == 0;
    if (moved) quiet_fastdds_warnings();
    mf::dds::EventRecord e;
    e.severity = mf::dds::EventSeverity::kError;
    e.kind = mf::dds::EventKind::kFault;
    e.text = fmt::format(
        "DDS transport thread {} spun on its CPU ({:.0f} % of {} ms, {} waits): most likely Fast DDS 2.9's "
        "shared-memory listener stuck on a message whose sender left before it was read (fixed in Fast DDS 2.12.1, "
        "eProsima/Fast-DDS#3992). {} What comes to this process on that shared-memory port is lost from now on "
        "(discovery, commands and replies come over UDP too; a 1 kHz stream does not): restart it when the floor is "
        "safe.",
        spin.tid, 100 * spin.share, mf::realtime::SpinWatch::kWindowNs / 1'000'000, spin.switches,
        moved ? "It now runs SCHED_IDLE, only when its CPU is otherwise idle, so that the other services' transport "
                "threads run again; Fast DDS's warnings (one per spin) are off in this process."
              : "It could not be taken off its scheduling.");
    spdlog::error("{}", e.text);
    rt.events().post(e);
  }
}

// Every 10 s, once the threads are placed: the kernel's memory monitors onto the real-time cores
// (common/realtime/memory_monitor_placement.hpp), a kdamond that restarted included. MAGFLOOR_MEMORY_MONITORS=leave
// leaves them where the host put them.
void place_memory_monitors(Runtime::Impl& impl) {
  const int64_t now = mf::dds::monotonic_ns();
  if (now < impl.next_monitor_placement_ns || !impl.table_logged) return;
  impl.next_monitor_placement_ns = now + 10'000'000'000;
  auto& policy = mf::realtime::ThreadPolicy::instance();
  const char* env = std::getenv("MAGFLOOR_MEMORY_MONITORS");
  if ((env && std::string(env) == "leave") || !policy.realtime_permitted()) return;
  const auto placed = mf::realtime::keep_memory_monitors_on(policy.realtime_cpus());
  if (placed.moved || (placed.refused && !impl.monitor_refusal_logged)) spdlog::info("{}", placed.text);
  impl.monitor_refusal_logged = impl.monitor_refusal_logged || placed.refused;
}

// Once a second, on the command thread: every loop's lateness (since start and over the last second).
void report_loops(Runtime::Impl& impl, const std::string& instance) {
  const int64_t now = mf::dds::monotonic_ns();
  if (now < impl.next_loop_report_ns) return;
  impl.next_loop_report_ns = now + 1'000'000'000;
  std::lock_guard lock(impl.loops_mutex);
  if (impl.loops.empty()) return;
  if (!impl.loop_writer) return;
  const int64_t rss = resident_kb();
  for (auto& loop : impl.loops) {
    const auto counts = loop->stats.counts();
    const auto all = loop->stats.snapshot(counts);
    const auto window = loop->stats.snapshot(counts, &loop->last);
    loop->last = counts;
    mf::msg::LoopReport r;
    r.instance(mf::translate::bounded(instance, 48));
    r.loop(mf::translate::bounded(loop->name, 24));
    const int64_t wall = mf::dds::wall_ns();
    r.stamp().measured_ns(wall);
    r.stamp().published_ns(wall);
    r.period_s(loop->period_s);
    r.cycles(all.cycles);
    r.overruns(all.overruns);
    r.lateness_p50_us(static_cast<float>(all.lateness_p50_us));
    r.lateness_p99_us(static_cast<float>(all.lateness_p99_us));
    r.lateness_max_us(static_cast<float>(all.lateness_max_us));
    r.window_p50_us(static_cast<float>(window.lateness_p50_us));
    r.window_p99_us(static_cast<float>(window.lateness_p99_us));
    r.longest_input_gap_ms(static_cast<float>(all.longest_input_gap_ms));
    r.lateness_max_at_ns(all.lateness_max_at_ns);
    r.longest_input_gap_at_ns(all.longest_input_gap_at_ns);
    r.rss_kb(rss);
    const auto gap = loop->stats.take_window_gap();
    r.window_longest_input_gap_ms(static_cast<float>(static_cast<double>(gap.gap_ns) * 1e-6));
    r.window_longest_input_gap_at_ns(gap.gap_ns ? gap.at_ns : 0);
    impl.loop_writer->write(r);
  }
}

}  // namespace

mf::realtime::LoopStats& Runtime::loop_stats(const std::string& loop, double period_s) {
  std::lock_guard lock(impl_->loops_mutex);
  if (!impl_->loop_writer)
    impl_->loop_writer = std::make_unique<mf::dds::Writer<mf::msg::LoopReportPubSubType>>(*participant_, mf::dds::kLoopReportTopic);
  impl_->loops.push_back(std::make_unique<Impl::Loop>());
  impl_->loops.back()->name = loop;
  impl_->loops.back()->period_s = period_s;
  return impl_->loops.back()->stats;
}

Runtime::~Runtime() {
  request_stop();
  if (impl_ && impl_->command_thread.joinable()) impl_->command_thread.join();
  if (impl_ && impl_->signal_thread.joinable()) {
    {
      std::lock_guard lock(impl_->exit_mutex);
      impl_->exiting = true;
    }
    impl_->exit_cv.notify_all();
    pthread_kill(impl_->signal_thread.native_handle(), SIGTERM);
    impl_->signal_thread.join();
  }
  if (impl_ && impl_->state_writer) impl_->state_writer->dispose(impl_->state_msg);
  // The command reader's listener posts to the events (a commanding peer that leaves): it goes first.
  impl_.reset();
  report_security_errors_to(nullptr);
  if (participant_) participant_->set_event_sink(nullptr);
  events_.reset();
  participant_.reset();
}

void Runtime::request_stop() {
  stop_ = true;
  if (impl_) impl_->cv.notify_all();
}

bool Runtime::wait_for_stop(std::chrono::milliseconds timeout) {
  std::unique_lock lock(impl_->mutex);
  return impl_->cv.wait_for(lock, timeout, [this] { return stop_.load(); });
}

void Runtime::on_command(std::function<CommandResult(const mf::msg::Command&)> handler) {
  std::lock_guard lock(impl_->mutex);
  impl_->handler = std::move(handler);
}

void Runtime::set_state(Lifecycle state, const std::string& detail) {
  if (state == Lifecycle::kActive && !threads_placed_) {
    // Everything is made by now: the stream port's receive thread feeds the loops, the threads DDS made with the
    // participant are its transport, every other thread is a helper (thread_policy.hpp). The loops place themselves
    // as they start.
    threads_placed_ = true;
    auto& policy = mf::realtime::ThreadPolicy::instance();
    for (const pid_t tid : participant_->stream_threads())
      spdlog::info("stream receive thread {}: {}", tid,
                   policy.place(tid, "dds-stream", mf::realtime::ThreadClass::kFeed).text());
    // One line for the lot, each different placement once (a refusal shows beside the rest).
    const auto transport = participant_->transport_threads();
    std::vector<std::string> placed;
    for (const pid_t tid : transport) {
      const std::string text = policy.place(tid, "dds-transport", mf::realtime::ThreadClass::kTransport).text();
      if (std::find(placed.begin(), placed.end(), text) == placed.end()) placed.push_back(text);
    }
    if (!transport.empty()) spdlog::info("{} DDS transport threads: {}", transport.size(), fmt::join(placed, "; "));
    policy.settle_unplaced();
    spdlog::info("{}", policy.lock_memory());
    impl_->table_due_ns = mf::dds::monotonic_ns() + 1'000'000'000;  // the loops have entered by then
  }
  state_ = state;
  if (state != Lifecycle::kConfigured) impl_->started = true;
  auto& m = impl_->state_msg;
  m.state(to_msg(state));
  m.detail(mf::translate::bounded(detail, 160));
  const int64_t now = mf::dds::wall_ns();
  m.stamp().measured_ns(now);
  m.stamp().published_ns(now);
  impl_->state_writer->write(m);
}

int Runtime::main(int argc, char** argv, const std::string& service_name,
                  const std::function<void(CLI::App&)>& add_options, const std::function<int(Runtime&)>& body) {
  ServiceOptions opt;
  CLI::App app{"MagFloor " + service_name + " service"};
  app.add_option("--installation", opt.installation, "installation name in deploy/config/")->capture_default_str();
  app.add_option("--config", opt.config_file, "installation file (overrides --installation)");
  app.add_option("--log-level", opt.log_level, "trace, debug, info, warn, error")->capture_default_str();
  app.add_option("--domain", opt.domain, "DDS domain id (overrides the installation's)");
  app.add_option("--qos", opt.qos_file, "Fast DDS XML profiles file");
  app.add_option("--dds-profile", opt.dds_profile, "participant profile (overrides the installation's)");
  app.add_option("--discovery-server", opt.discovery_server, "ip:port of a Fast DDS discovery server");
  app.add_option("--instance", opt.instance, "instance name shown in mf/service/state and events");
  app.add_option("--security-dir", opt.security_dir,
                 "DDS Security: the directory ./magfloor certs made; this service's identity is its instance name");
  if (add_options) add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  const auto level = spdlog::level::from_str(opt.log_level);
  if (level == spdlog::level::off && opt.log_level != "off") {
    std::fprintf(stderr, "%s: --log-level '%s' is not one of trace, debug, info, warn, error, off\n",
                 service_name.c_str(), opt.log_level.c_str());
    return 2;
  }
  std::unique_ptr<Runtime> rt(new Runtime());
  rt->service_ = service_name;
  mf::realtime::ThreadPolicy::instance().set_service(service_name);  // before any thread is placed
  rt->instance_ = opt.instance.empty() ? service_name : opt.instance;
  auto logger = spdlog::stderr_color_mt(rt->instance_);
  logger->set_pattern("%H:%M:%S.%e %^%-5l%$ [%n] %v");
  logger->set_level(level);
  spdlog::set_default_logger(logger);
  install_crash_report(rt->instance_);
  install_thread_dump();

  try {
    rt->config_file_ = opt.config_file.empty()
                           ? mf::config::find_installation(opt.installation, mf::config::default_config_dirs()).string()
                           : opt.config_file;
    rt->installation_ = mf::config::load_installation_file(rt->config_file_);
  } catch (const mf::config::ConfigError& e) {
    spdlog::error("configuration refused, nothing started: {}", e.what());
    return 2;
  }

  const sigset_t stop_signals = block_stop_signals();
  if (!die_with_launcher()) {
    spdlog::error("the launcher that started {} is gone; not starting", rt->instance_);
    return 1;
  }
  route_fastdds_log_to_spdlog();
  try {
    rt->impl_ = std::make_unique<Impl>();
    const auto& net = rt->installation_.network();
    mf::dds::ParticipantOptions popt;
    popt.domain_id = opt.domain.value_or(net.domain_id());
    popt.profile = opt.dds_profile.empty() ? net.participant_profile() : opt.dds_profile;
    popt.qos_file = opt.qos_file;
    popt.name = rt->instance_;
    popt.discovery_server = opt.discovery_server.empty() ? net.discovery_server() : opt.discovery_server;
    popt.security_dir = mf::security::security_dir_for(rt->installation_, rt->config_file_, opt.security_dir);
    rt->participant_ = std::make_unique<mf::dds::Participant>(popt);
    rt->events_ = std::make_unique<mf::dds::EventPublisher>(*rt->participant_, rt->instance_);
    rt->participant_->set_event_sink(rt->events_.get());
    report_security_errors_to(rt->events_.get());
    auto& impl = *rt->impl_;
    impl.state_writer = std::make_unique<mf::dds::Writer<mf::msg::ServiceStatePubSubType>>(*rt->participant_,
                                                                                            mf::dds::kServiceStateTopic);
    impl.command_reader = std::make_unique<mf::dds::Reader<mf::msg::CommandPubSubType>>(
        *rt->participant_, mf::dds::kCommandTopic, rt->events_.get());
    impl.reply_writer = std::make_unique<mf::dds::Writer<mf::msg::CommandReplyPubSubType>>(*rt->participant_,
                                                                                            mf::dds::kCommandReplyTopic);
    impl.state_msg.instance(mf::translate::bounded(rt->instance_, 48));
    impl.state_msg.service(mf::translate::bounded(service_name, 32));
    impl.state_msg.installation(mf::translate::bounded(rt->installation_.name(), 64));
    impl.state_msg.host(mf::translate::bounded(hostname(), 64));
    impl.state_msg.pid(static_cast<int32_t>(getpid()));
    spdlog::info("{} on DDS domain {} ({}{}), installation {} from {}", rt->instance_, popt.domain_id, popt.profile,
                 popt.security_dir.empty() ? "" : ", DDS Security with " + popt.security_dir,
                 rt->installation_.name(), rt->config_file_);
  } catch (const std::exception& e) {
    spdlog::error("DDS set-up failed, nothing started: {}", e.what());
    return 1;
  }

  Runtime* self = rt.get();
  rt->impl_->signal_thread = std::thread([self, stop_signals] {
    auto& impl = *self->impl_;
    const int sig = wait_for_stop_signal(stop_signals, impl.started, self->instance());
    std::unique_lock lock(impl.exit_mutex);
    if (impl.exiting) return;
    if (!self->stop_requested()) spdlog::info("signal {} received, stopping", sig);
    self->request_stop();
    // A stop that hangs (a DDS teardown stuck on a dead peer) must not leave the process running, least of all
    // after its launcher is gone (the signal may be the launcher's death): it ends hard after kStopGrace.
    if (!impl.exit_cv.wait_for(lock, kStopGrace, [&] { return impl.exiting; })) {
      std::fprintf(stderr, "%s: not stopped %lld s after signal %d, exiting now; what each of its threads is doing:\n%s",
                   self->instance().c_str(), static_cast<long long>(kStopGrace.count()), sig, dump_threads().c_str());
      _exit(3);
    }
  });
  rt->impl_->command_thread = std::thread([self] {
    auto& impl = *self->impl_;
    mf::realtime::ThreadPolicy::instance().enter("mf-commands", mf::realtime::ThreadClass::kHelper);
    mf::msg::Command cmd;
    mf::dds::ReplyCache answered;
    while (!self->stop_requested()) {
      if (const int64_t due = impl.table_due_ns.load(); due > 0 && mf::dds::monotonic_ns() > due) {
        impl.table_due_ns = 0;
        impl.table_logged = true;
        spdlog::info("threads:\n{}", mf::realtime::ThreadPolicy::instance().table());
      }
      report_loops(impl, self->instance_);
      prefault_shared_memory(impl);
      keep_cores_awake(impl);
      stop_spinning_transport(*self, impl);
      place_memory_monitors(impl);
      self->participant().check_deadlines(mf::dds::monotonic_ns());
      if (!impl.command_reader->wait_for_data(std::chrono::milliseconds(kDeadlineCheckMs))) continue;
      while (impl.command_reader->take(cmd)) {
        if (!is_for(cmd, self->service_)) continue;
        CommandResult result{true, self->instance_ + " alive"};
        const std::string sender = cmd.sender().to_string();
        if (const auto before = answered.find(sender, cmd.request_id())) {
          result = {before->accepted, before->message};  // a client's repeat: answered again, not done twice
        } else if (cmd.kind() != mf::msg::CMD_PING) {
          std::function<CommandResult(const mf::msg::Command&)> handler;
          {
            std::lock_guard lock(impl.mutex);
            handler = impl.handler;
          }
          if (!handler) {
            if (cmd.target_service() == "*") continue;  // a broadcast this service has nothing to do with
            result = {false, self->instance_ + " does not handle this command"};
          } else {
            result = handler(cmd);
          }
          answered.remember(sender, cmd.request_id(), {result.accepted, result.message});
        }
        mf::msg::CommandReply reply;
        reply.request_id(cmd.request_id());
        reply.sender(cmd.sender());
        reply.responder(mf::translate::bounded(self->instance_, 48));
        reply.accepted(result.accepted);
        reply.message(mf::translate::bounded(result.message, 256));
        const int64_t now = mf::dds::wall_ns();
        reply.stamp().measured_ns(now);
        reply.stamp().published_ns(now);
        impl.reply_writer->write(reply);
      }
    }
  });

  int code = 0;
  try {
    code = body(*rt);
  } catch (const std::exception& e) {
    spdlog::error("stopped by an error: {}", e.what());
    code = 1;
  }
  rt->set_state(Lifecycle::kStopping, "stopping");
  spdlog::info("{} stopped", rt->instance_);
  return code;
}

int with_mover(Runtime& rt, int mover_id, const std::function<int(int)>& body) {
  for (int i = 0; i < rt.installation().movers_size(); ++i)
    if (static_cast<int>(rt.installation().movers(i).id()) == mover_id) return body(i);
  spdlog::error("mover {} is not in installation {}", mover_id, rt.installation().name());
  return 2;
}

}  // namespace mf::service
