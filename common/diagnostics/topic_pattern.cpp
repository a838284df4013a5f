#include "common/diagnostics/topic_pattern.hpp"

#include <fnmatch.h>

#include <sstream>

namespace mf::diagnostics {

TopicPattern::TopicPattern(const std::string& patterns) : text_(patterns) {
  std::stringstream in(patterns);
  std::string glob;
  while (std::getline(in, glob, ',')) {
    const auto b = glob.find_first_not_of(" \t");
    if (b == std::string::npos) continue;
    globs_.push_back(glob.substr(b, glob.find_last_not_of(" \t") - b + 1));
  }
}

bool TopicPattern::matches(const std::string& topic) const {
  if (globs_.empty()) return true;
  for (const std::string& g : globs_)
    if (fnmatch(g.c_str(), topic.c_str(), 0) == 0) return true;  // no FNM_PATHNAME: '*' crosses '/'
  return false;
}

}  // namespace mf::diagnostics
