#pragma once
// A Fast DDS GUID, GUID prefix or other id as the text Fast DDS itself prints ("01.0f.78.fd...|0.0.6.2").
#include <sstream>
#include <string>

namespace mf::introspection {

template <class Id>
std::string id_text(const Id& id) {
  std::ostringstream s;
  s << id;
  return s.str();
}

}  // namespace mf::introspection
