#include "common/config/parameters.hpp"

#include <cmath>
#include <sstream>

#include <google/protobuf/text_format.h>

#include "common/config/loader.hpp"
#include "common/config/validate.hpp"

namespace mf::config {

namespace {

namespace pb = google::protobuf;

// The numeric field at `path` below `root` and the message holding it; "" when found, else why not.
std::string find_parameter(pb::Message& root, const std::string& path, pb::Message*& holder, const pb::FieldDescriptor*& field,
                           bool mutate) {
  pb::Message* m = &root;
  std::stringstream parts(path);
  std::string part, done;
  std::getline(parts, part, '.');
  while (true) {
    const pb::FieldDescriptor* f = m->GetDescriptor()->FindFieldByName(part);
    const std::string here = done.empty() ? part : done + "." + part;
    if (!f) return "no parameter '" + here + "' in the installation schema";
    if (f->is_repeated()) return "'" + here + "' is a list: it cannot be set as one value";
    std::string next;
    const bool last = !std::getline(parts, next, '.');
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      if (last) return "'" + here + "' is a group of parameters, not one";
      m = mutate ? m->GetReflection()->MutableMessage(m, f)
                 : const_cast<pb::Message*>(&m->GetReflection()->GetMessage(*m, f));
      done = here;
      part = next;
      continue;
    }
    if (!last) return "'" + here + "' has no parameter '" + next + "'";
    holder = m;
    field = f;
    return "";
  }
}

std::string number_text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

std::string get_parameter(const Installation& installation, const std::string& path, std::string& text) {
  pb::Message* m = nullptr;
  const pb::FieldDescriptor* f = nullptr;
  if (auto why = find_parameter(const_cast<Installation&>(installation), path, m, f, false); !why.empty()) return why;
  const pb::Reflection* r = m->GetReflection();
  double v = 0;
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_DOUBLE: v = r->GetDouble(*m, f); break;
    case pb::FieldDescriptor::CPPTYPE_FLOAT: v = r->GetFloat(*m, f); break;
    case pb::FieldDescriptor::CPPTYPE_UINT32: v = r->GetUInt32(*m, f); break;
    case pb::FieldDescriptor::CPPTYPE_INT32: v = r->GetInt32(*m, f); break;
    case pb::FieldDescriptor::CPPTYPE_BOOL: v = r->GetBool(*m, f) ? 1 : 0; break;
    default: return "'" + path + "' is not a number";
  }
  const auto& o = f->options();
  const std::string unit = o.HasExtension(mf::config::unit) ? " " + o.GetExtension(mf::config::unit) : "";
  text = path + " = " + number_text(v) + unit;
  std::string bounds;
  if (o.HasExtension(mf::config::min)) bounds += "min " + number_text(o.GetExtension(mf::config::min)) + unit;
  if (o.HasExtension(mf::config::max))
    bounds += (bounds.empty() ? "" : ", ") + std::string("max ") + number_text(o.GetExtension(mf::config::max)) + unit;
  if (o.GetExtension(mf::config::positive)) bounds += (bounds.empty() ? "" : ", ") + std::string("above 0");
  if (f->has_default_value() && f->cpp_type() == pb::FieldDescriptor::CPPTYPE_DOUBLE)
    bounds += (bounds.empty() ? "" : ", ") + std::string("default ") + number_text(f->default_value_double()) + unit;
  if (!bounds.empty()) text += " (" + bounds + ")";
  return "";
}

std::string set_parameter(Installation& installation, const std::string& path, double value) {
  Installation copy = installation;
  pb::Message* m = nullptr;
  const pb::FieldDescriptor* f = nullptr;
  if (auto why = find_parameter(copy, path, m, f, true); !why.empty()) return why;
  {
    const std::string& here = path;
    if (!std::isfinite(value)) return "'" + here + "': value is not a finite number";
    const pb::Reflection* r = m->GetReflection();
    switch (f->cpp_type()) {
      case pb::FieldDescriptor::CPPTYPE_DOUBLE: r->SetDouble(m, f, value); break;
      case pb::FieldDescriptor::CPPTYPE_FLOAT: r->SetFloat(m, f, static_cast<float>(value)); break;
      case pb::FieldDescriptor::CPPTYPE_UINT32:
        if (value < 0 || value != std::floor(value)) return "'" + here + "' takes a whole number of at least 0";
        r->SetUInt32(m, f, static_cast<uint32_t>(value));
        break;
      case pb::FieldDescriptor::CPPTYPE_INT32:
        if (value != std::floor(value)) return "'" + here + "' takes a whole number";
        r->SetInt32(m, f, static_cast<int32_t>(value));
        break;
      case pb::FieldDescriptor::CPPTYPE_BOOL: r->SetBool(m, f, value != 0); break;
      default: return "'" + here + "' is not a number";
    }
  }
  try {
    pb::TextFormat::ParseInfoTree none;
    validate_installation(copy, none, "parameter");
  } catch (const ConfigError& e) {
    return e.message().empty() ? e.what() : "field '" + e.field() + "': " + e.message();
  }
  installation = copy;
  return "";
}

}  // namespace mf::config
