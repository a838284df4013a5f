// magfloor-security: the DDS Security documents of the floor, generated from deploy/topics.textproto (issue 20), and
// the check a participant runs on its own files. tools/security/magfloor-certs (./magfloor certs) calls it and signs
// what it writes with openssl.
//   governance --streams encrypt|sign --out FILE     which topics are protected and how
//   permissions --not-after ISO --out FILE NAME...   one grant per identity
//   identities --installation NAME                   every identity an installation needs: its services, the tools
//   role NAME                                        the role of an identity name (exit 1 if it is none)
//   check --dir DIR --identity NAME                  what a participant with that identity would find wrong
#include <ctime>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "common/config/loader.hpp"
#include "common/launch/launch_plan.hpp"
#include "common/security/access_documents.hpp"
#include "common/security/access_roles.hpp"
#include "common/security/identity_check.hpp"

namespace {

void write(const std::string& file, const std::string& text) {
  if (file.empty()) {
    std::cout << text;
    return;
  }
  std::ofstream out(file);
  if (!(out << text)) throw mf::security::SecurityError("could not write " + file);
}

std::string utc_text(std::time_t t) {
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", std::gmtime(&t));
  return text;
}

// Its services' instances, then one identity per tool role (the operators' and the observers'; the test suite
// issues its own "tests" identities).
std::vector<std::string> identities_of(const std::string& installation) {
  const auto file = mf::config::find_installation(installation, mf::config::default_config_dirs());
  const auto plan = mf::launch::launch_plan(mf::config::load_installation_file(file.string()), {});
  std::vector<std::string> names;
  for (const auto& p : plan) names.push_back(p.instance);
  for (const auto& role : mf::security::known_roles())
    if (role.kind != mf::security::RoleKind::kService && std::string(role.name) != "tests") names.emplace_back(role.name);
  return names;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"magfloor-security: DDS Security governance and permissions from the topic table"};
  app.require_subcommand(1);
  std::string topics_file = mf::config::default_topic_table_file().string(), out, streams = "encrypt";
  app.add_option("--topics", topics_file, "the topic table")->capture_default_str();

  auto* governance = app.add_subcommand("governance", "the governance document (unsigned XML)");
  governance->add_option("--streams", streams, "the 1 kHz streams' protection: encrypt or sign")->capture_default_str();
  governance->add_option("--out", out, "file (default: standard output)");

  std::string not_before, not_after;
  std::vector<std::string> names;
  auto* permissions = app.add_subcommand("permissions", "the permissions document (unsigned XML), a grant per identity");
  permissions->add_option("--not-before", not_before, "grants valid from (UTC, YYYY-MM-DDThh:mm:ss; default a day ago)");
  permissions->add_option("--not-after", not_after, "grants valid until (UTC, YYYY-MM-DDThh:mm:ss)")->required();
  permissions->add_option("--out", out, "file (default: standard output)");
  permissions->add_option("identity", names, "identity names (controller/0, amplifier/3, spy, ...)");

  std::string installation;
  auto* identities = app.add_subcommand("identities", "every identity an installation needs, one per line");
  identities->add_option("--installation", installation, "installation name in deploy/config/")->required();

  std::string name;
  auto* role = app.add_subcommand("role", "the role of an identity name");
  role->add_option("name", name)->required();

  std::string dir;
  auto* check = app.add_subcommand("check", "verify an identity's files as its participant will at start");
  check->add_option("--dir", dir, "security directory (magfloor-certs init --out)")->required();
  check->add_option("--identity", name, "identity name")->required();
  CLI11_PARSE(app, argc, argv);

  try {
    if (*role) {
      std::cout << mf::security::role_of(name) << "\n";
    } else if (*identities) {
      for (const auto& n : identities_of(installation)) std::cout << n << "\n";
    } else if (*check) {
      const auto grant = mf::security::verify_identity(mf::security::files_in(dir, name), name, std::time(nullptr));
      std::cout << name << ": identity, CAs and signed documents verify; may publish " << grant.publish.size()
                << " topics and subscribe to " << grant.subscribe.size() << "\n";
    } else {
      const auto table = mf::config::load_topic_table(topics_file);
      if (*governance) {
        write(out, mf::security::governance_xml(table, mf::security::parse_stream_protection(streams)));
      } else {
        if (not_before.empty()) not_before = utc_text(std::time(nullptr) - 86400);
        write(out, mf::security::permissions_xml(table, names, {not_before, not_after}));
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "magfloor-security: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
