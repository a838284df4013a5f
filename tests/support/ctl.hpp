#pragma once
// magfloorctl from a multi-process test, on the test's own DDS domain.
#include <chrono>
#include <string>
#include <vector>

#include "tests/support/process.hpp"

namespace mf::testing {

using CtlResult = Finished;  // exit_code -1 if it did not exit within `wait`

// `timeout_s` > 0 adds --timeout (seconds magfloorctl waits for answers); `wait` bounds the whole run. `prefix`
// runs it elsewhere (a test bed host: TestBed::on's ip netns exec ... env ...).
CtlResult run_ctl(std::vector<std::string> args, int timeout_s, std::chrono::milliseconds wait,
                  const std::vector<std::string>& prefix = {});

// For an idempotent command (a goal, disable): a fresh magfloorctl discovers the stack from scratch, and on a 2-core
// host the stack's real-time threads can hold its discovery past the timeout, so an unanswered one is sent again,
// twice at most; a refusal is not retried.
CtlResult run_ctl_idempotent(const std::vector<std::string>& args, int timeout_s, std::chrono::milliseconds wait,
                             const std::vector<std::string>& prefix = {});

}  // namespace mf::testing
