#pragma once

namespace mf::dds {
// Registers the type objects of every IDL file (and so of nested types), once per process, so that the
// participant announces full type information and a spy can print samples by discovered type.
void register_type_objects();
}  // namespace mf::dds
