#include "common/net/port_reservation.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "common/net/udp_socket.hpp"

namespace mf::net {
namespace {

TEST(PortRange, ParsesTheKernelsEphemeralRange) {
  const auto r = parse_port_range("32768\t60999\n");
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->first, 32768);
  EXPECT_EQ(r->last, 60999);
  EXPECT_TRUE(r->contains(51001));
  EXPECT_FALSE(r->contains(7400));
  EXPECT_FALSE(parse_port_range("60999 32768").has_value());
  EXPECT_FALSE(parse_port_range("32768").has_value());
  EXPECT_FALSE(parse_port_range("32768 70000").has_value());
}

TEST(PortList, ParsesReservedPortsAndRejectsWhatIsNotAList) {
  const auto none = parse_port_list("\n");
  ASSERT_TRUE(none.has_value());
  EXPECT_TRUE(none->empty());
  const auto l = parse_port_list("51001,51010,60000-60010\n");
  ASSERT_TRUE(l.has_value());
  ASSERT_EQ(l->size(), 3u);
  EXPECT_TRUE((*l)[0].contains(51001));
  EXPECT_FALSE((*l)[0].contains(51002));
  EXPECT_TRUE((*l)[2].contains(60005));
  EXPECT_FALSE(parse_port_list("51001,,51010").has_value());
  EXPECT_FALSE(parse_port_list("51001-").has_value());
  EXPECT_FALSE(parse_port_list("port 5").has_value());
}

TEST(PortStanding, SaysWhatThisNamespacesKernelSays) {
  std::ifstream range_file("/proc/sys/net/ipv4/ip_local_port_range");
  std::string range_text((std::istreambuf_iterator<char>(range_file)), {});
  const auto range = parse_port_range(range_text);
  ASSERT_TRUE(range.has_value()) << range_text;
  EXPECT_TRUE(port_standing(range->first).ephemeral);
  EXPECT_FALSE(port_standing(static_cast<uint16_t>(range->first - 1)).ephemeral);
  EXPECT_EQ(port_risk_warning(static_cast<uint16_t>(range->first - 1)), "");
}

uint16_t bound_port(int fd) {
  sockaddr_in a{};
  socklen_t n = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  return ntohs(a.sin_port);
}

// A socket given an ephemeral port, as a DDS participant's outgoing one is: the gateway that wanted that port
// names who holds it.
TEST(UdpPortHolders, AFailedBindNamesTheProcessHoldingThePort) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in any{};
  any.sin_family = AF_INET;
  any.sin_addr.s_addr = htonl(INADDR_ANY);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&any), sizeof any), 0);
  const uint16_t port = bound_port(fd);
  const std::string me = "pid " + std::to_string(getpid()) + " (net_test)";
  const auto holders = udp_port_holders(port);
  ASSERT_EQ(holders.size(), 1u);
  EXPECT_EQ(holders[0], me);
  try {
    UdpSocket::bind("127.0.0.1", port);
    ADD_FAILURE() << "bound a port another socket holds";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Address already in use"), std::string::npos) << what;
    EXPECT_NE(what.find("by " + me), std::string::npos) << what;
    if (port_standing(port).at_risk()) {
      EXPECT_NE(what.find("ip_local_reserved_ports"), std::string::npos) << what;
    }
    std::printf("%s\n", what.c_str());
  }
  ::close(fd);
  EXPECT_TRUE(udp_port_holders(port).empty());
}

}  // namespace
}  // namespace mf::net
