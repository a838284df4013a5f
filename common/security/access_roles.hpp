#pragma once
// Who may do what on the floor's DDS domain (issue 20): every participant has an identity named ROLE or
// ROLE/INSTANCE ("controller/0", "amplifier/3", "spy/alice-laptop"), and its role decides its grant. The grant is
// read off deploy/topics.textproto, the single source: a role may publish exactly the topics the table names it as a
// writer of and subscribe to those it reads. Observers (spy, recorder) may read every topic of the table and write
// none. No DDS here: tools/security generates the documents from it, and a participant checks its own grant with it.
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "common/config/topic_table.pb.h"
#include "common/security/security_error.hpp"

namespace mf::security {

enum class RoleKind { kService, kOperator, kObserver };

struct Role {
  const char* name;
  RoleKind kind;
};

// Every role the floor knows, services first.
const std::vector<Role>& known_roles();
// The role of an identity name; throws SecurityError naming what is wrong: an unknown role, or an instance with other
// characters than letters, digits, '.', '_' and '-' (a ',' or '=' would change the certificate's subject).
std::string role_of(std::string_view identity);
RoleKind kind_of(std::string_view role);
// The certificate subject of an identity as Fast DDS's access control compares it (RFC 2253, most specific first).
std::string subject_name(std::string_view identity);
// The folder of an identity under a security directory's identities/: "amplifier/3" -> "amplifier.3".
std::string identity_folder(std::string_view identity);

struct TopicGrant {
  std::set<std::string> publish;
  std::set<std::string> subscribe;
};

// What `role` may publish and subscribe to by the table. Throws SecurityError if the table names a role it does not
// know (a typo there would silently lock a service out).
TopicGrant grant_for(const mf::config::TopicTable& table, std::string_view role);
// Every role the table names that known_roles() does not have, as "topic: role" (empty: the table is sound).
std::vector<std::string> unknown_roles_in(const mf::config::TopicTable& table);

}  // namespace mf::security
