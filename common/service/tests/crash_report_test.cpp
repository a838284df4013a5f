// A service that faults names the signal, the address, its thread and a backtrace on stderr, and still dies by the
// signal (the launcher's "killed by signal 11" and a core where the host keeps them depend on it).
#include "common/service/crash_report.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <functional>
#include <string>

namespace {

struct Death {
  int signal = 0;
  std::string stderr_text;
};

// Runs `fault` in a child with the report installed; its stderr and how it ended.
Death die_in_child(const std::function<void()>& fault) {
  int fds[2];
  EXPECT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    mf::service::install_crash_report("crash-test");
    fault();
    _exit(0);
  }
  close(fds[1]);
  Death d;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof(buf))) > 0;) d.stderr_text.append(buf, static_cast<size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  d.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return d;
}

void null_write() {
  prctl(PR_SET_NAME, "mf-faulty", 0, 0, 0);
  *static_cast<volatile int*>(nullptr) = 1;
}

TEST(CrashReport, ASegfaultIsNamedWithItsAddressThreadAndBacktraceAndStillKills) {
  const Death d = die_in_child(null_write);
  EXPECT_EQ(d.signal, SIGSEGV);
  EXPECT_NE(d.stderr_text.find("crash-test: fatal signal 11 (SIGSEGV) at address 0x0 in thread mf-faulty (tid "),
            std::string::npos) << d.stderr_text;
  // glibc's frames name the module: this test binary is in the backtrace.
  EXPECT_NE(d.stderr_text.find("crash_report_test("), std::string::npos) << d.stderr_text;
}

TEST(CrashReport, AFaultOnAnotherThreadNamesThatThread) {
  const Death d = die_in_child([] {
    pthread_t t;
    pthread_create(&t, nullptr, [](void*) -> void* { null_write(); return nullptr; }, nullptr);
    pthread_join(t, nullptr);
  });
  EXPECT_EQ(d.signal, SIGSEGV);
  EXPECT_NE(d.stderr_text.find("in thread mf-faulty"), std::string::npos) << d.stderr_text;
}

TEST(CrashReport, AnAbortIsNamedWithoutAnAddress) {
  const Death d = die_in_child([] { std::abort(); });
  EXPECT_EQ(d.signal, SIGABRT);
  EXPECT_NE(d.stderr_text.find("crash-test: fatal signal 6 (SIGABRT) in thread "), std::string::npos) << d.stderr_text;
}

TEST(CrashReport, AStackOverflowOnTheMainThreadIsStillReported) {
  const Death d = die_in_child([] {
    std::function<int(int)> deeper = [&](int n) -> int {
      volatile char pad[4096];
      pad[0] = static_cast<char>(n);
      return deeper(n + 1) + pad[0];
    };
    deeper(0);
  });
  EXPECT_EQ(d.signal, SIGSEGV);
  EXPECT_NE(d.stderr_text.find("fatal signal 11 (SIGSEGV)"), std::string::npos) << d.stderr_text;
}

}  // namespace
