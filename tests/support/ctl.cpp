#include "tests/support/ctl.hpp"

#include <sys/wait.h>

#include "tests/support/process.hpp"

namespace mf::testing {

CtlResult run_ctl(std::vector<std::string> args, int timeout_s, std::chrono::milliseconds wait,
                  const std::vector<std::string>& prefix) {
  std::vector<std::string> argv = prefix;
  argv.push_back(bin_path("magfloorctl"));
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--domain", std::to_string(test_domain_id())});
  if (timeout_s > 0) argv.insert(argv.end(), {"--timeout", std::to_string(timeout_s)});
  return run_to_exit(argv, wait);
}

CtlResult run_ctl_idempotent(const std::vector<std::string>& args, int timeout_s, std::chrono::milliseconds wait,
                             const std::vector<std::string>& prefix) {
  auto r = run_ctl(args, timeout_s, wait, prefix);
  for (int retry = 0; retry < 2 && r.exit_code != 0 && r.output.find("answered") != std::string::npos; ++retry)
    r = run_ctl(args, timeout_s, wait, prefix);
  return r;
}

}  // namespace mf::testing
