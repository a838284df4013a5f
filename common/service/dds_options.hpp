#pragma once
// The DDS options of a tool that is not a service (the spy, the recorder): --domain, --dds-profile, --qos,
// --discovery-server, --security-dir and --identity, defaulting to $MAGFLOOR_DOMAIN, $MAGFLOOR_DDS_PROFILE,
// $MAGFLOOR_DISCOVERY_SERVER, $MAGFLOOR_SECURITY_DIR and $MAGFLOOR_IDENTITY (else `role`) as magfloorctl's do.
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

#include "common/config/domain_environment.hpp"
#include "common/dds/participant.hpp"

namespace mf::service {

inline void add_dds_options(CLI::App& app, dds::ParticipantOptions& o, const std::string& role) {
  if (const auto d = config::domain_from_environment()) o.domain_id = *d;
  if (const char* p = std::getenv("MAGFLOOR_DDS_PROFILE"); p && *p) o.profile = p;
  if (const char* s = std::getenv("MAGFLOOR_DISCOVERY_SERVER"); s && *s) o.discovery_server = s;
  app.add_option("--domain", o.domain_id, "DDS domain id ($MAGFLOOR_DOMAIN)")->capture_default_str();
  app.add_option("--dds-profile", o.profile, "participant profile ($MAGFLOOR_DDS_PROFILE)")->capture_default_str();
  app.add_option("--qos", o.qos_file, "Fast DDS XML profiles file");
  app.add_option("--discovery-server", o.discovery_server, "ip:port of a discovery server ($MAGFLOOR_DISCOVERY_SERVER)");
  dds::use_tool_identity(o, role);
  if (o.identity.empty()) o.identity = role;
  app.add_option("--security-dir", o.security_dir,
                 "DDS Security: the floor's security directory ($MAGFLOOR_SECURITY_DIR)");
  app.add_option("--identity", o.identity, "DDS Security: this tool's identity ($MAGFLOOR_IDENTITY)")
      ->capture_default_str();
}

}  // namespace mf::service
