#include "common/service/thread_dump.hpp"

#include <cxxabi.h>
#include <dlfcn.h>
#include <execinfo.h>
#include <linux/futex.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "common/realtime/thread_policy.hpp"

namespace mf::service {
namespace {

constexpr int kMaxFrames = 48;
// The handler's own frame and the kernel's signal trampoline (libc's __restore_rt) come first in each stack.
constexpr int kHandlerFrames = 2;

enum CaptureState : int { kIdle, kAsked, kTaking, kTaken };

// One stack at a time (g_dump_mutex): the asked thread takes it in its handler, the dumper names its frames.
struct Capture {
  std::atomic<int> state{kIdle};
  std::atomic<pid_t> tid{0};
  void* frames[kMaxFrames] = {};
  int depth = 0;
};
Capture g_capture;
std::mutex g_dump_mutex;

int dump_signal() { return SIGRTMIN + 2; }

// Async-signal-safe: atomics and backtrace() (warmed by install_crash_report, which loads libgcc's unwinder).
void on_dump_signal(int) {
  const int saved_errno = errno;
  int asked = kAsked;
  if (mf::realtime::own_tid() == g_capture.tid.load() && g_capture.state.compare_exchange_strong(asked, kTaking)) {
    g_capture.depth = backtrace(g_capture.frames, kMaxFrames);
    g_capture.state.store(kTaken);
  }
  errno = saved_errno;
}

// "S (sleeping) in futex_wait_queue": the state letter from stat (after the name's closing parenthesis) and the
// kernel function it waits in.
std::string kernel_state(pid_t tid) {
  const std::string stat = mf::realtime::task_file_line(tid, "stat");
  const size_t close = stat.rfind(')');
  if (close == std::string::npos || close + 2 >= stat.size()) return "gone";
  const char state = stat[close + 2];
  const char* what = state == 'R' ? "running" : state == 'S' ? "sleeping" : state == 'D' ? "held in the kernel"
                   : state == 'T' || state == 't' ? "stopped" : "other";
  std::string text = fmt::format("{} ({})", state, what);
  if (const std::string wchan = mf::realtime::task_file_line(tid, "wchan"); !wchan.empty() && wchan != "0")
    text += " in " + wchan;
  return text;
}

// A wait on a futex shared between processes: Fast DDS's shared-memory ports, whose listener gives its port up as
// broken when the wait is interrupted (Fast DDS 2.9: "SHM Listener on port ... failure: Interrupted system call", then
// "NOT Healthy"; so too when a debugger attaches). Such a thread is not asked for its stack.
bool waits_on_shared_futex(pid_t tid) {
  std::istringstream call(mf::realtime::task_file_line(tid, "syscall"));
  long number = -1;
  unsigned long address = 0, op = 0;
  call >> number >> std::hex >> address >> op;
  return call && number == SYS_futex && (op & FUTEX_PRIVATE_FLAG) == 0;
}

std::string demangled(const char* symbol) {
  int status = 0;
  std::unique_ptr<char, decltype(&std::free)> name(abi::__cxa_demangle(symbol, nullptr, nullptr, &status), &std::free);
  return status == 0 && name ? name.get() : symbol;
}

// A shared library's exported function by name; anything else as module+offset, what addr2line takes.
std::string frame_text(void* address) {
  Dl_info info{};
  if (!dladdr(address, &info) || !info.dli_fname) return fmt::format("{}", address);
  std::string module = info.dli_fname;
  module = module.substr(module.rfind('/') + 1);
  const auto* at = static_cast<const char*>(address);
  if (info.dli_sname && info.dli_saddr)
    return fmt::format("{}+{:#x} ({})", demangled(info.dli_sname), at - static_cast<const char*>(info.dli_saddr), module);
  return fmt::format("{}+{:#x}", module, at - static_cast<const char*>(info.dli_fbase));
}

// Asks `tid` for its stack; empty if it does not answer within `answer_within`.
std::vector<void*> stack_of(pid_t tid, std::chrono::milliseconds answer_within) {
  g_capture.tid.store(tid);
  g_capture.state.store(kAsked);
  std::vector<void*> frames;
  if (syscall(SYS_tgkill, getpid(), tid, dump_signal()) == 0) {
    const auto until = std::chrono::steady_clock::now() + answer_within;
    while (g_capture.state.load() != kTaken && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  int asked = kAsked;
  if (!g_capture.state.compare_exchange_strong(asked, kIdle)) {
    while (g_capture.state.load() != kTaken) std::this_thread::yield();  // it answered just now: a few frames more
    frames.assign(g_capture.frames + std::min(kHandlerFrames, g_capture.depth), g_capture.frames + g_capture.depth);
  }
  g_capture.tid.store(0);
  g_capture.state.store(kIdle);
  return frames;
}

}  // namespace

void install_thread_dump() {
  struct sigaction sa {};
  sa.sa_handler = on_dump_signal;
  sa.sa_flags = SA_RESTART;
  sigemptyset(&sa.sa_mask);
  sigaction(dump_signal(), &sa, nullptr);
}

std::string dump_threads(std::chrono::milliseconds answer_within) {
  std::lock_guard lock(g_dump_mutex);
  std::ostringstream out;
  for (const pid_t tid : mf::realtime::own_thread_ids()) {
    out << fmt::format("thread {} \"{}\"{}, {}, {}:\n", tid, mf::realtime::thread_name(tid),
                       tid == mf::realtime::own_tid() ? " (this one)" : "", mf::realtime::scheduling_of(tid), kernel_state(tid));
    if (waits_on_shared_futex(tid)) {
      out << "  (no stack: it waits on a futex in shared memory, a Fast DDS shared-memory port that a signal would "
             "break)\n";
      continue;
    }
    const auto frames = stack_of(tid, answer_within);
    if (frames.empty()) out << "  (no stack: it did not answer within " << answer_within.count() << " ms)\n";
    for (size_t i = 0; i < frames.size(); ++i) out << fmt::format("  #{} {}\n", i, frame_text(frames[i]));
  }
  return out.str();
}

}  // namespace mf::service
