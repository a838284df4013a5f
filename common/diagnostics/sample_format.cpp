#include "common/diagnostics/sample_format.hpp"

#include <cmath>
#include <vector>

namespace mf::diagnostics {
namespace {

struct Segment {
  std::string name;  // member name; empty for a bare index
  int index = -1;    // element index, -1 for a member
};

// "a.b[2].c" -> {a}, {b}, {"",2}, {c}
std::vector<Segment> split_path(const std::string& path) {
  std::vector<Segment> out;
  std::string name;
  for (size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.') {
      if (!name.empty()) out.push_back({name, -1});
      name.clear();
    } else if (c == '[') {
      if (!name.empty()) out.push_back({name, -1});
      name.clear();
      const size_t close = path.find(']', i);
      out.push_back({"", std::stoi(path.substr(i + 1, close - i - 1))});
      i = close;
    } else {
      name += c;
    }
  }
  if (!name.empty()) out.push_back({name, -1});
  return out;
}

// The path up to its last '[i]' when that is the last segment: "a.b[3]" -> "a.b"; otherwise "".
std::string array_base(const std::string& path) {
  if (path.empty() || path.back() != ']') return "";
  return path.substr(0, path.rfind('['));
}

std::string label(const std::string& path, size_t from) {
  return path.substr(from);
}

bool is_text(const ScalarValue& v) { return std::holds_alternative<std::string>(v); }

std::string scalar_text(const ScalarValue& v) {
  if (is_text(v)) return "\"" + std::get<std::string>(v) + "\"";
  return value_text(v);
}

}  // namespace

std::string yaml_text(const Fields& fields, int indent) {
  std::string out;
  std::vector<std::string> open;  // struct prefixes printed so far ("stamp", "samples[0]")
  for (size_t i = 0; i < fields.size();) {
    const std::string& path = fields[i].path;
    const std::string base = array_base(path);
    // The enclosing struct of this field (or of its array).
    const std::string owner_path = base.empty() ? path : base;
    const size_t dot = owner_path.rfind('.');
    const std::string owner = dot == std::string::npos ? "" : owner_path.substr(0, dot);
    // Close the structs that do not contain this field, open the ones that do.
    while (!open.empty() && owner.rfind(open.back() + ".", 0) != 0 && owner != open.back()) open.pop_back();
    size_t from = open.empty() ? 0 : open.back().size() + 1;
    while (from < owner.size()) {
      const size_t next = owner.find('.', from);
      const std::string prefix = owner.substr(0, next == std::string::npos ? owner.size() : next);
      out += std::string(static_cast<size_t>(indent) + 2 * open.size(), ' ') + label(prefix, from) + ":\n";
      open.push_back(prefix);
      from = prefix.size() + 1;
    }
    const std::string pad(static_cast<size_t>(indent) + 2 * open.size(), ' ');
    const size_t name_from = owner.empty() ? 0 : owner.size() + 1;
    if (!base.empty()) {
      std::string line = pad + label(base, name_from) + ": [";
      size_t j = i;
      for (; j < fields.size() && array_base(fields[j].path) == base; ++j)
        line += (j > i ? ", " : "") + scalar_text(fields[j].value);
      out += line + "]\n";
      i = j;
    } else {
      out += pad + label(path, name_from) + ": " + scalar_text(fields[i].value) + "\n";
      ++i;
    }
  }
  return out;
}

nlohmann::json json_object(const Fields& fields) {
  nlohmann::json root = nlohmann::json::object();
  for (const Field& f : fields) {
    nlohmann::json* node = &root;
    for (const Segment& s : split_path(f.path)) {
      if (s.index >= 0) {
        if (!node->is_array()) *node = nlohmann::json::array();
        while (node->size() <= static_cast<size_t>(s.index)) node->push_back(nullptr);
        node = &(*node)[static_cast<size_t>(s.index)];
      } else {
        node = &(*node)[s.name];
      }
    }
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_floating_point_v<T>) {
            if (std::isfinite(v)) *node = v;
            else *node = value_text(v);  // JSON has no NaN: "nan", "inf", "-inf"
          } else {
            *node = v;
          }
        },
        f.value);
  }
  return root;
}

}  // namespace mf::diagnostics
