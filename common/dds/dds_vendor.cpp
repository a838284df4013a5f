#include "common/dds/dds_vendor.hpp"

#include <array>
#include <utility>

#include <fmt/format.h>

namespace mf::dds {

std::string dds_vendor_name(uint8_t major, uint8_t minor) {
  // The OMG's list of DDS vendor ids (https://www.dds-foundation.org/dds-rtps-vendor-and-product-ids/).
  static constexpr std::array<std::pair<uint8_t, const char*>, 20> kVendors{{
      {0x01, "RTI Connext DDS"},      {0x02, "ADLINK OpenSplice DDS"}, {0x03, "OCI OpenDDS"},
      {0x04, "MilSoft Mil-DDS"},      {0x05, "Kongsberg InterCOM DDS"}, {0x06, "Twin Oaks CoreDX DDS"},
      {0x07, "Lakota Technical DDS"}, {0x08, "ICOUP Consulting DDS"},   {0x09, "ETRI DDS"},
      {0x0a, "RTI Connext DDS Micro"}, {0x0b, "ADLINK Vortex Cafe"},    {0x0c, "PrismTech DDS"},
      {0x0d, "ADLINK Vortex Lite"},   {0x0e, "Technicolor Qeo"},        {0x0f, "eProsima Fast DDS"},
      {0x10, "Eclipse Cyclone DDS"},  {0x11, "GurumNetworks GurumDDS"}, {0x12, "Atostek RustDDS"},
      {0x13, "Nanjing Zhenrong ZRDDS"}, {0x14, "S2E Software Dust DDS"},
  }};
  if (major == 0x01)
    for (const auto& [id, name] : kVendors)
      if (id == minor) return name;
  return fmt::format("vendor {:02x}.{:02x}", major, minor);
}

}  // namespace mf::dds
