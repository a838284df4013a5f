#include "common/config/parameters.hpp"

#include <cmath>
#include <sstream>

#include <google/protobuf/text_format.h>

#include "common/config/loader.hpp"
#include "common/config/validate.hpp"

namespace mf::config {

std::string set_parameter(Installation& installation, const std::string& path, double value) {
  namespace pb = google::protobuf;
  Installation copy = installation;
  pb::Message* m = &copy;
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
      m = m->GetReflection()->MutableMessage(m, f);
      done = here;
      part = next;
      continue;
    }
    if (!last) return "'" + here + "' has no parameter '" + next + "'";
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
    break;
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
