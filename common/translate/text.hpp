#pragma once
#include <string>

namespace mf::translate {

// A string cut to fit an IDL string<N> (N characters), never mid UTF-8 sequence.
inline std::string bounded(const std::string& s, size_t n) {
  if (s.size() <= n) return s;
  size_t cut = n;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return s.substr(0, cut);
}

}  // namespace mf::translate
