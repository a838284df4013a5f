#include "common/net/port_reservation.hpp"

#include <dirent.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

namespace mf::net {
namespace {

std::optional<uint16_t> parse_port(const std::string& text) {
  if (text.empty() || text.size() > 5 || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const unsigned long v = std::stoul(text);
  if (v > 65535) return std::nullopt;
  return static_cast<uint16_t>(v);
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\n") - a + 1);
}

// The inodes of the sockets bound to local `port` in /proc/net/udp ("sl local_address rem_address st ... inode").
std::set<unsigned long> udp_inodes(uint16_t port) {
  std::set<unsigned long> inodes;
  std::ifstream in("/proc/net/udp");
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string slot, local, remote, state, queues, timer, retransmits, uid, timeout;
    unsigned long inode = 0;
    if (!(f >> slot >> local >> remote >> state >> queues >> timer >> retransmits >> uid >> timeout >> inode)) continue;
    const auto colon = local.find(':');
    if (colon == std::string::npos) continue;
    if (std::stoul(local.substr(colon + 1), nullptr, 16) == port) inodes.insert(inode);
  }
  return inodes;
}

}  // namespace

std::optional<PortRange> parse_port_range(const std::string& text) {
  std::istringstream in(text);
  std::string a, b, extra;
  if (!(in >> a >> b) || (in >> extra)) return std::nullopt;
  const auto first = parse_port(a), last = parse_port(b);
  if (!first || !last || *first > *last) return std::nullopt;
  return PortRange{*first, *last};
}

std::optional<std::vector<PortRange>> parse_port_list(const std::string& text) {
  std::vector<PortRange> out;
  const std::string all = trim(text);
  if (all.empty()) return out;
  std::istringstream in(all);
  for (std::string item; std::getline(in, item, ',');) {
    item = trim(item);
    const auto dash = item.find('-');
    const auto first = parse_port(item.substr(0, dash));
    const auto last = dash == std::string::npos ? first : parse_port(item.substr(dash + 1));
    if (!first || !last || *first > *last) return std::nullopt;
    out.push_back({*first, *last});
  }
  return out;
}

PortStanding port_standing(uint16_t port) {
  PortStanding s;
  if (const auto range = parse_port_range(read_all("/proc/sys/net/ipv4/ip_local_port_range")))
    s.ephemeral = range->contains(port);
  if (const auto reserved = parse_port_list(read_all("/proc/sys/net/ipv4/ip_local_reserved_ports")))
    for (const PortRange& r : *reserved) s.reserved = s.reserved || r.contains(port);
  return s;
}

std::vector<std::string> udp_port_holders(uint16_t port) {
  std::set<unsigned long> inodes = udp_inodes(port);
  std::vector<std::string> out;
  if (inodes.empty()) return out;
  DIR* proc = opendir("/proc");
  for (dirent* p = proc ? readdir(proc) : nullptr; p && !inodes.empty(); p = readdir(proc)) {
    const std::string pid = p->d_name;
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string fd_dir = "/proc/" + pid + "/fd";
    DIR* fds = opendir(fd_dir.c_str());
    for (dirent* f = fds ? readdir(fds) : nullptr; f; f = readdir(fds)) {
      char target[64] = {};
      const std::string link = fd_dir + "/" + f->d_name;
      if (readlink(link.c_str(), target, sizeof target - 1) <= 0) continue;
      unsigned long inode = 0;
      if (std::sscanf(target, "socket:[%lu]", &inode) != 1 || !inodes.erase(inode)) continue;
      out.push_back("pid " + pid + " (" + trim(read_all("/proc/" + pid + "/comm")) + ")");
    }
    if (fds) closedir(fds);
  }
  if (proc) closedir(proc);
  if (!inodes.empty()) out.push_back("a socket of another process");
  return out;
}

std::string port_risk_warning(uint16_t port) {
  if (!port_standing(port).at_risk()) return "";
  return "UDP port " + std::to_string(port) +
         " lies in the kernel's ephemeral range and is not reserved: any process's outgoing socket may take it "
         "(./magfloor setup reserves the sensor ports: net.ipv4.ip_local_reserved_ports)";
}

}  // namespace mf::net
