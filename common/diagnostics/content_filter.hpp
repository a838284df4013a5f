#pragma once
// A content filter over flattened samples, in the DDS SQL filter grammar's spirit:
//   position_m[2] > 0.005 and (mover_id = 0 or not valid)
//   source = 'amplifier/3'
// Comparisons: = == != <> < <= > >=; combined with and / or / not (any case) and parentheses; literals are
// numbers, 'text' or "text", true and false. A bare field is true when non-zero.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/diagnostics/fields.hpp"

namespace mf::diagnostics {

class FilterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ContentFilter {
 public:
  ContentFilter() = default;  // matches everything
  // Throws FilterError naming the position and what was expected.
  explicit ContentFilter(const std::string& expression);

  const std::string& expression() const { return expression_; }
  bool empty() const { return root_ == nullptr; }
  bool matches(const Fields& sample) const;
  // The field paths the expression uses that this sample lacks (empty: all there), for a clear error.
  std::vector<std::string> unknown_fields(const Fields& sample) const;

  struct Node;

 private:
  std::string expression_;
  std::shared_ptr<const Node> root_;
};

}  // namespace mf::diagnostics
