#include "common/diagnostics/fields.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace mf::diagnostics {

std::string value_text(const ScalarValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) return v;
        else if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
        else return fmt::format("{}", v);  // fmt's default is the shortest round-trip form
      },
      value);
}

double value_number(const ScalarValue& value) {
  return std::visit(
      [](const auto& v) -> double {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) return std::numeric_limits<double>::quiet_NaN();
        else return static_cast<double>(v);
      },
      value);
}

const Field* find_field(const Fields& fields, const std::string& path) {
  for (const Field& f : fields)
    if (f.path == path) return &f;
  return nullptr;
}

}  // namespace mf::diagnostics
