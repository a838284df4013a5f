#include "common/security/access_documents.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "common/config/loader.hpp"
#include "common/security/access_roles.hpp"

namespace mf::security {
namespace {

const mf::config::TopicTable& table() {
  static const auto t = mf::config::load_topic_table(mf::config::default_topic_table_file());
  return t;
}

tinyxml2::XMLElement* first(tinyxml2::XMLElement* e, std::initializer_list<const char*> path) {
  for (const char* name : path) e = e ? e->FirstChildElement(name) : nullptr;
  return e;
}

std::string text(tinyxml2::XMLElement* e, const char* name) {
  auto* c = e->FirstChildElement(name);
  return c && c->GetText() ? c->GetText() : "";
}

TEST(Governance, ProtectsEveryTopicAndKeepsStrangersOut) {
  for (const auto streams : {StreamProtection::kEncrypt, StreamProtection::kSign}) {
    const std::string xml = governance_xml(table(), streams);
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS);
    auto* rule = first(doc.RootElement(), {"domain_access_rules", "domain_rule"});
    ASSERT_NE(rule, nullptr);
    EXPECT_EQ(text(rule, "allow_unauthenticated_participants"), "false");
    EXPECT_EQ(text(rule, "enable_join_access_control"), "true");
    EXPECT_EQ(text(rule, "discovery_protection_kind"), "ENCRYPT");
    EXPECT_EQ(text(rule, "liveliness_protection_kind"), "ENCRYPT");
    std::map<std::string, tinyxml2::XMLElement*> rules;
    for (auto* r = first(rule, {"topic_access_rules", "topic_rule"}); r; r = r->NextSiblingElement("topic_rule"))
      rules[text(r, "topic_expression")] = r;
    ASSERT_EQ(rules.size(), static_cast<size_t>(table().topic_size()) + 1);  // and "*"
    for (const auto& t : table().topic()) {
      auto* r = rules.at(t.name());
      EXPECT_EQ(text(r, "enable_write_access_control"), "true") << t.name();
      EXPECT_EQ(text(r, "enable_read_access_control"), "true") << t.name();
      const bool signed_only = t.stream() && streams == StreamProtection::kSign;
      EXPECT_EQ(text(r, "data_protection_kind"), signed_only ? "SIGN" : "ENCRYPT") << t.name();
      EXPECT_EQ(text(r, "metadata_protection_kind"), t.stream() ? "NONE" : "ENCRYPT") << t.name();
    }
  }
  EXPECT_THROW(parse_stream_protection("plain"), SecurityError);
}

TEST(Permissions, OneGrantPerIdentityDenyingByDefault) {
  const std::vector<std::string> ids{"controller/0", "amplifier/3", "spy"};
  const std::string xml = permissions_xml(table(), ids, {"2026-01-01T00:00:00", "2036-01-01T00:00:00"});
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS);
  size_t n = 0;
  for (auto* g = first(doc.RootElement(), {"permissions", "grant"}); g; g = g->NextSiblingElement("grant"), ++n) {
    ASSERT_LT(n, ids.size());
    EXPECT_EQ(std::string(g->Attribute("name")), ids[n]);
    EXPECT_EQ(text(g, "subject_name"), subject_name(ids[n]));
    EXPECT_EQ(text(g, "default"), "DENY");
    EXPECT_EQ(text(g->FirstChildElement("validity"), "not_after"), "2036-01-01T00:00:00");
    std::set<std::string> published;
    for (auto* t = first(g, {"allow_rule", "publish", "topics", "topic"}); t; t = t->NextSiblingElement("topic"))
      published.insert(t->GetText());
    EXPECT_EQ(published, grant_for(table(), role_of(ids[n])).publish) << ids[n];
  }
  EXPECT_EQ(n, ids.size());
  EXPECT_EQ(first(doc.RootElement(), {"permissions", "grant"})->NextSiblingElement("grant")->NextSiblingElement("grant")
                ->FirstChildElement("allow_rule")->FirstChildElement("publish"),
            nullptr);  // the spy publishes nothing
  EXPECT_THROW(permissions_xml(table(), {"intruder"}, {"2026-01-01T00:00:00", "2036-01-01T00:00:00"}), SecurityError);
}

}  // namespace
}  // namespace mf::security
