#include "common/dds/dds_vendor.hpp"

#include <gtest/gtest.h>

namespace mf::dds {
namespace {

TEST(DdsVendor, NamesTheAssignedIdsAndShowsAnyOther) {
  EXPECT_EQ(dds_vendor_name(0x01, 0x0f), "eProsima Fast DDS");
  EXPECT_EQ(dds_vendor_name(0x01, 0x10), "Eclipse Cyclone DDS");
  EXPECT_EQ(dds_vendor_name(0x01, 0x01), "RTI Connext DDS");
  EXPECT_EQ(dds_vendor_name(0x01, 0x2a), "vendor 01.2a");
  EXPECT_EQ(dds_vendor_name(0x00, 0x00), "vendor 00.00");
}

}  // namespace
}  // namespace mf::dds
