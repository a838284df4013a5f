#pragma once
// What the numbers of an enumerated field mean, for the recorder's sidecar: the contract carries its enums as
// octets (idl/: fastddsgen 2.3 marks types with enums unbounded), so a recording says "state 2" and this says
// "2 failsafe". One place beside the other IDL <-> domain translations.
#include <string>

namespace mf::translate {

// "0 idle; 1 active; 2 failsafe; 3 fault; 4 self-test" for a topic's enumerated field (array elements as
// drive_state[i]), "" for any other field.
std::string enum_legend(const std::string& topic, const std::string& field_path);

}  // namespace mf::translate
