#pragma once
// The DDS implementation a participant runs, from the vendor id of its RTPS messages (RTPS 2.5 §8.3.3.1, the ids
// the OMG assigns): what the spy shows of a network that mixes vendors (issue 25).
#include <cstdint>
#include <string>

namespace mf::dds {

// "eProsima Fast DDS" for 01.0f, "Eclipse Cyclone DDS" for 01.10, ...; an id not assigned: "vendor 01.2a".
std::string dds_vendor_name(uint8_t major, uint8_t minor);

}  // namespace mf::dds
