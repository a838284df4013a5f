// A service that hangs can say what each of its threads is doing: the thread's name, its kernel state and its own
// stack, with shared libraries' frames by name; a thread that cannot answer is listed without one, and the dump
// still returns.
#include "common/service/thread_dump.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <new>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "common/service/crash_report.hpp"

// Outside the anonymous namespace and exported (the test links with ENABLE_EXPORTS): dladdr names it.
namespace thread_dump_test {

struct Parking {
  std::mutex mutex;
  std::condition_variable cv;
  bool released = false;
  std::atomic<pid_t> tid{0};
};

__attribute__((noinline)) void parked_in_a_named_wait(Parking& p, const char* name, bool block_signals) {
  pthread_setname_np(pthread_self(), name);
  if (block_signals) {
    sigset_t all;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, nullptr);
  }
  p.tid = static_cast<pid_t>(syscall(SYS_gettid));
  std::unique_lock lock(p.mutex);
  p.cv.wait(lock, [&] { return p.released; });
}

}  // namespace thread_dump_test

namespace {

using thread_dump_test::Parking;

class ThreadDump : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mf::service::install_crash_report("dump-test");  // warms backtrace() for the handler, as Runtime::main does
    mf::service::install_thread_dump();
  }
};

struct ParkedThread {
  Parking parking;
  std::thread thread;
  ParkedThread(const char* name, bool block_signals)
      : thread([this, name, block_signals] { thread_dump_test::parked_in_a_named_wait(parking, name, block_signals); }) {
    while (!parking.tid.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // into the wait
  }
  ~ParkedThread() {
    {
      std::lock_guard lock(parking.mutex);
      parking.released = true;
    }
    parking.cv.notify_all();
    thread.join();
  }
};

// The block of text about thread `tid`: from its heading to the next thread's.
std::string block_of(const std::string& dump, pid_t tid) {
  const size_t at = dump.find(fmt::format("thread {} ", tid));
  if (at == std::string::npos) return "";
  return dump.substr(at, dump.find("\nthread ", at) - at);
}

TEST_F(ThreadDump, AWaitingThreadIsNamedWithItsStateAndItsOwnStack) {
  ParkedThread parked("mf-parked", false);
  const std::string dump = mf::service::dump_threads();
  const std::string block = block_of(dump, parked.parking.tid);
  ASSERT_FALSE(block.empty()) << dump;
  EXPECT_NE(block.find("\"mf-parked\""), std::string::npos) << block;
  EXPECT_NE(block.find("S (sleeping)"), std::string::npos) << block;
  EXPECT_NE(block.find("thread_dump_test::parked_in_a_named_wait(thread_dump_test::Parking&, char const*, bool)+0x"),
            std::string::npos) << block;
  EXPECT_NE(block.find("(libc.so.6)"), std::string::npos) << block;  // the wait itself, inside glibc
  // Its stack starts where it waits, not in the handler that took it.
  EXPECT_EQ(block.find("on_dump_signal"), std::string::npos) << block;
}

TEST_F(ThreadDump, TheDumpingThreadListsItselfToo) {
  const pid_t self = static_cast<pid_t>(syscall(SYS_gettid));
  const std::string block = block_of(mf::service::dump_threads(), self);
  EXPECT_NE(block.find("(this one)"), std::string::npos) << block;
  EXPECT_NE(block.find("mf::service::dump_threads"), std::string::npos) << block;
}

TEST_F(ThreadDump, AThreadThatCannotAnswerIsListedWithoutAStackAndTheNextDumpIsWhole) {
  std::string first;
  pid_t deaf_tid = 0;
  {
    ParkedThread deaf("mf-deaf", true);
    deaf_tid = deaf.parking.tid;
    const auto start = std::chrono::steady_clock::now();
    first = mf::service::dump_threads(std::chrono::milliseconds(50));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  }  // it unblocks nothing and ends; its pending signal dies with it
  const std::string block = block_of(first, deaf_tid);
  EXPECT_NE(block.find("\"mf-deaf\""), std::string::npos) << first;
  EXPECT_NE(block.find("(no stack: it did not answer within 50 ms)"), std::string::npos) << block;

  ParkedThread parked("mf-parked", false);
  const std::string second = block_of(mf::service::dump_threads(), parked.parking.tid);
  EXPECT_NE(second.find("parked_in_a_named_wait"), std::string::npos) << second;
}

// Fast DDS's shared-memory listener waits on a process-shared condition variable and gives its port up when the
// wait is interrupted: a thread so waiting is listed, not signalled.
TEST_F(ThreadDump, AThreadWaitingOnSharedMemoryIsNotInterrupted) {
  struct Shared {
    pthread_mutex_t mutex;
    pthread_cond_t cv;
    bool released;
  };
  void* memory = mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(memory, MAP_FAILED);
  auto* shared = new (memory) Shared{};
  pthread_mutexattr_t ma;
  pthread_mutexattr_init(&ma);
  pthread_mutexattr_setpshared(&ma, PTHREAD_PROCESS_SHARED);
  pthread_mutex_init(&shared->mutex, &ma);
  pthread_condattr_t ca;
  pthread_condattr_init(&ca);
  pthread_condattr_setpshared(&ca, PTHREAD_PROCESS_SHARED);
  pthread_cond_init(&shared->cv, &ca);
  std::atomic<pid_t> tid{0};
  std::thread t([&] {
    pthread_setname_np(pthread_self(), "mf-shm-wait");
    tid = static_cast<pid_t>(syscall(SYS_gettid));
    pthread_mutex_lock(&shared->mutex);
    while (!shared->released) pthread_cond_wait(&shared->cv, &shared->mutex);
    pthread_mutex_unlock(&shared->mutex);
  });
  while (!tid.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::string block = block_of(mf::service::dump_threads(), tid);
  pthread_mutex_lock(&shared->mutex);
  shared->released = true;
  pthread_cond_broadcast(&shared->cv);
  pthread_mutex_unlock(&shared->mutex);
  t.join();
  munmap(memory, sizeof(Shared));
  EXPECT_NE(block.find("\"mf-shm-wait\""), std::string::npos) << block;
  EXPECT_NE(block.find("(no stack: it waits on a futex in shared memory"), std::string::npos) << block;
  EXPECT_EQ(block.find("#0 "), std::string::npos) << block;
}

}  // namespace
