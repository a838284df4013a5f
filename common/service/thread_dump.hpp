#pragma once
// What every thread of this process is doing, for a service that hangs: a start-up that never reaches active (seen:
// a planner and an amplifier of a MagFloor, once each in about 20 starts, their participant silent, not caught in a
// debugger), or a stop that outlasts its grace. Per thread: its id, name, scheduling, the kernel's state and wait
// channel, and its own stack, taken by the thread itself in a signal handler (glibc's backtrace(), made safe there
// by install_crash_report's first call) and named here with dladdr: a shared library's frames by symbol (demangled),
// an executable's as module+offset (`addr2line -e <module> <offset>`).
#include <chrono>
#include <string>

namespace mf::service {

// Once per process, before dump_threads (Runtime::main does it). Takes the signal SIGRTMIN+2.
void install_thread_dump();

// One block per thread of this process, the caller's own included. Helper threads only: it reads /proc, allocates,
// and waits up to `answer_within` for each thread to take its stack (a thread with the signal blocked, or held in
// the kernel in state D, is listed without one). A thread waiting on a futex shared between processes is not
// signalled: Fast DDS 2.9's shared-memory listener drops its port when its wait is interrupted. A thread's wait
// that the signal interrupts otherwise goes on as before (SA_RESTART; glibc's condition variables and sigwait go
// back to waiting; PeriodicTimer sleeps on).
std::string dump_threads(std::chrono::milliseconds answer_within = std::chrono::milliseconds(200));

}  // namespace mf::service
