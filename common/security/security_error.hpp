#pragma once
// What every refusal of common/security throws: the file, or the name, and the reason, in words.
#include <stdexcept>

namespace mf::security {

class SecurityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mf::security
