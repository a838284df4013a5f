#pragma once
// A sensor's listening port and the kernel's ephemeral ports. The Vicon stream's 51001 and the laser rig's 51010 lie
// in Linux's default ephemeral range (32768-60999): any process's outgoing socket, a Fast DDS participant's among
// them (every participant holds one), may be given such a port, and the gateway can then not bind it. Reserving the
// ports (net.ipv4.ip_local_reserved_ports, per network namespace; `./magfloor setup` does it for the host) keeps
// them for their listener. When a bind fails anyway, the holder is named.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mf::net {

struct PortRange {
  uint16_t first = 0, last = 0;
  bool contains(uint16_t port) const { return port >= first && port <= last; }
};

// "32768\t60999" (ip_local_port_range).
std::optional<PortRange> parse_port_range(const std::string& text);
// "51001,51010,60000-60010" (ip_local_reserved_ports; empty: none). nullopt if the text is not such a list.
std::optional<std::vector<PortRange>> parse_port_list(const std::string& text);

// What this network namespace's kernel says about `port`.
struct PortStanding {
  bool ephemeral = false;  // in ip_local_port_range
  bool reserved = false;   // in ip_local_reserved_ports
  bool at_risk() const { return ephemeral && !reserved; }
};
PortStanding port_standing(uint16_t port);

// Who holds UDP `port` in this namespace: "pid 1234 (magfloor-sim)", one per holder; "a socket of another process"
// where /proc does not say (another user's). Empty if no socket is bound to it.
std::vector<std::string> udp_port_holders(uint16_t port);

// The warning a gateway logs at start for a port at risk, empty if it is not.
std::string port_risk_warning(uint16_t port);

}  // namespace mf::net
