#include "common/service/crash_report.hpp"

#include <execinfo.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "common/realtime/thread_policy.hpp"

namespace mf::service {
namespace {

// The handler may only call async-signal-safe functions: no stdio, no allocation. backtrace() is made safe by a
// first call outside it (which loads libgcc's unwinder).
char g_instance[64] = "service";
constexpr int kFatalSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

const char* signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGABRT: return "SIGABRT";
  }
  return "?";
}

class Line {
 public:
  Line& text(const char* s) {
    while (*s && used_ < sizeof(buf_)) buf_[used_++] = *s++;
    return *this;
  }
  Line& decimal(uint64_t v) {
    char digits[24];
    int n = 0;
    do digits[n++] = static_cast<char>('0' + v % 10); while ((v /= 10) && n < 24);
    while (n && used_ < sizeof(buf_)) buf_[used_++] = digits[--n];
    return *this;
  }
  Line& hex(uint64_t v) {
    text("0x");
    char digits[16];
    int n = 0;
    do digits[n++] = "0123456789abcdef"[v & 0xf]; while ((v >>= 4) && n < 16);
    while (n && used_ < sizeof(buf_)) buf_[used_++] = digits[--n];
    return *this;
  }
  void write_to(int fd) const {
    size_t done = 0;
    while (done < used_) {
      const ssize_t w = ::write(fd, buf_ + done, used_ - done);
      if (w <= 0) return;
      done += static_cast<size_t>(w);
    }
  }

 private:
  char buf_[512];
  size_t used_ = 0;
};

void on_fatal_signal(int sig, siginfo_t* info, void*) {
  char thread[17] = {};
  prctl(PR_GET_NAME, thread, 0, 0, 0);
  Line line;
  line.text(g_instance).text(": fatal signal ").decimal(static_cast<uint64_t>(sig)).text(" (").text(signal_name(sig));
  if (sig != SIGABRT) line.text(") at address ").hex(reinterpret_cast<uintptr_t>(info->si_addr));
  else line.text(")");
  line.text(" in thread ").text(thread).text(" (tid ").decimal(static_cast<uint64_t>(mf::realtime::own_tid()))
      .text("); backtrace:\n");
  line.write_to(STDERR_FILENO);
  void* frames[64];
  backtrace_symbols_fd(frames, backtrace(frames, 64), STDERR_FILENO);
  // SA_RESETHAND put the default action back: the same signal again ends the process as the kernel would have.
  raise(sig);
}

}  // namespace

void install_crash_report(std::string_view instance) {
  const size_t n = std::min(instance.size(), sizeof(g_instance) - 1);
  std::memcpy(g_instance, instance.data(), n);
  g_instance[n] = '\0';
  void* warm[1];
  backtrace(warm, 1);
  static char alternate_stack[64 * 1024];
  stack_t ss{};
  ss.ss_sp = alternate_stack;
  ss.ss_size = sizeof(alternate_stack);
  sigaltstack(&ss, nullptr);
  struct sigaction sa {};
  sa.sa_sigaction = on_fatal_signal;
  sa.sa_flags = SA_SIGINFO | SA_ONSTACK | SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  for (const int sig : kFatalSignals) sigaction(sig, &sa, nullptr);
}

}  // namespace mf::service
