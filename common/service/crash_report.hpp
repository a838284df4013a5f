#pragma once
// A service killed by a fault (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) says so in its own log before it dies:
// which signal, the faulting address, the thread's name and id, and a backtrace (glibc's, as module+offset; decode
// with `addr2line -e <module> <offset>`). Then the signal's default action runs, so the launcher still sees the
// process killed by it and a core is still dumped where the host keeps them. Installed by Runtime::main before
// anything else starts; a stop that hangs is the signal thread's business, not this.
#include <string_view>

namespace mf::service {

// Once per process, from the main thread (its alternate signal stack lets a stack overflow there be reported too).
void install_crash_report(std::string_view instance);

}  // namespace mf::service
