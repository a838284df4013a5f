#include "common/security/access_roles.hpp"

#include <algorithm>

namespace mf::security {

const std::vector<Role>& known_roles() {
  static const std::vector<Role> roles{
      {"supervisor", RoleKind::kService}, {"sim", RoleKind::kService},          {"camera-gw", RoleKind::kService},
      {"laser-gw", RoleKind::kService},   {"pose-fusion", RoleKind::kService},  {"controller", RoleKind::kService},
      {"planner", RoleKind::kService},    {"amplifier", RoleKind::kService},    {"magfloorctl", RoleKind::kOperator},
      {"hmi", RoleKind::kOperator},       {"spy", RoleKind::kObserver},         {"recorder", RoleKind::kObserver},
      {"magfloor-soak", RoleKind::kObserver}, {"tests", RoleKind::kObserver}};
  return roles;
}

namespace {

const Role* find_role(std::string_view name) {
  const auto& roles = known_roles();
  const auto it = std::find_if(roles.begin(), roles.end(), [&](const Role& r) { return name == r.name; });
  return it == roles.end() ? nullptr : &*it;
}

bool instance_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == '-';
}

std::string role_list() {
  std::string text;
  for (const auto& r : known_roles()) text += (text.empty() ? "" : " ") + std::string(r.name);
  return text;
}

// The spy and the recorder read whatever they are asked for; the soak and the tests only what the table says.
bool reads_everything(std::string_view role) { return role == "spy" || role == "recorder"; }

}  // namespace

std::string role_of(std::string_view identity) {
  const auto slash = identity.find('/');
  const std::string_view role = identity.substr(0, slash);
  if (!find_role(role))
    throw SecurityError("identity '" + std::string(identity) + "': '" + std::string(role) +
                        "' is not a role (one of " + role_list() + ")");
  if (slash != std::string_view::npos) {
    const std::string_view instance = identity.substr(slash + 1);
    if (instance.empty() || instance.size() > 48 || !std::all_of(instance.begin(), instance.end(), instance_char))
      throw SecurityError("identity '" + std::string(identity) +
                          "': the instance after '/' must be 1-48 letters, digits, '.', '_' or '-'");
  }
  return std::string(role);
}

RoleKind kind_of(std::string_view role) {
  const Role* r = find_role(role);
  if (!r) throw SecurityError("'" + std::string(role) + "' is not a role (one of " + role_list() + ")");
  return r->kind;
}

std::string subject_name(std::string_view identity) { return "CN=" + std::string(identity) + ",O=MagFloor"; }

std::string identity_folder(std::string_view identity) {
  std::string folder(identity);
  std::replace(folder.begin(), folder.end(), '/', '.');
  return folder;
}

std::vector<std::string> unknown_roles_in(const mf::config::TopicTable& table) {
  std::vector<std::string> unknown;
  for (const auto& t : table.topic()) {
    for (const auto& w : t.writers())
      if (!find_role(w)) unknown.push_back(t.name() + ": writer " + w);
    for (const auto& r : t.readers())
      if (!find_role(r)) unknown.push_back(t.name() + ": reader " + r);
  }
  return unknown;
}

TopicGrant grant_for(const mf::config::TopicTable& table, std::string_view role) {
  kind_of(role);  // throws for an unknown role
  if (const auto unknown = unknown_roles_in(table); !unknown.empty())
    throw SecurityError("the topic table names a role that is not one (" + unknown.front() + ")");
  TopicGrant grant;
  for (const auto& t : table.topic()) {
    if (std::find(t.writers().begin(), t.writers().end(), role) != t.writers().end()) grant.publish.insert(t.name());
    if (reads_everything(role) || std::find(t.readers().begin(), t.readers().end(), role) != t.readers().end())
      grant.subscribe.insert(t.name());
  }
  return grant;
}

}  // namespace mf::security
