#pragma once
// Topic selection as the spy and the recorder take it: "mf/pose,mf/controller/*" (comma-separated shell globs;
// '*' also matches '/'). An empty pattern selects every topic.
#include <string>
#include <vector>

namespace mf::diagnostics {

class TopicPattern {
 public:
  TopicPattern() = default;
  explicit TopicPattern(const std::string& patterns);
  bool matches(const std::string& topic) const;
  bool empty() const { return globs_.empty(); }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::vector<std::string> globs_;
};

}  // namespace mf::diagnostics
