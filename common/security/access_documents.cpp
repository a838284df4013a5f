#include "common/security/access_documents.hpp"

#include <tinyxml2.h>

#include "common/security/access_roles.hpp"

namespace mf::security {

StreamProtection parse_stream_protection(const std::string& text) {
  if (text == "encrypt") return StreamProtection::kEncrypt;
  if (text == "sign") return StreamProtection::kSign;
  throw SecurityError("stream protection '" + text + "': give encrypt or sign");
}

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

XMLElement* child(XMLElement* parent, const char* name, const std::string& text = "") {
  XMLElement* e = parent->GetDocument()->NewElement(name);
  if (!text.empty()) e->SetText(text.c_str());
  parent->InsertEndChild(e);
  return e;
}

XMLElement* root(XMLDocument& doc, const char* schema) {
  doc.InsertEndChild(doc.NewDeclaration());
  XMLElement* dds = doc.NewElement("dds");
  dds->SetAttribute("xmlns:xsi", "http://www.w3.org/2001/XMLSchema-instance");
  dds->SetAttribute("xsi:noNamespaceSchemaLocation", schema);
  doc.InsertEndChild(dds);
  return dds;
}

void add_domains(XMLElement* parent, DomainRange domains) {
  XMLElement* range = child(child(parent, "domains"), "id_range");
  child(range, "min", std::to_string(domains.min));
  child(range, "max", std::to_string(domains.max));
}

// §9.4.1.2.6: a topic rule. Streams: the payload alone is protected (one AES-GCM or GMAC pass per sample); the
// submessage around it is not, since a forged one carries no valid payload. Other topics are reliable: their
// heartbeats and acknacks are submessages too, so both are encrypted.
void add_topic_rule(XMLElement* rules, const std::string& expression, bool stream, StreamProtection streams) {
  XMLElement* rule = child(rules, "topic_rule");
  child(rule, "topic_expression", expression);
  child(rule, "enable_discovery_protection", "true");
  child(rule, "enable_liveliness_protection", "true");
  child(rule, "enable_read_access_control", "true");
  child(rule, "enable_write_access_control", "true");
  child(rule, "metadata_protection_kind", stream ? "NONE" : "ENCRYPT");
  child(rule, "data_protection_kind", !stream || streams == StreamProtection::kEncrypt ? "ENCRYPT" : "SIGN");
}

std::string text_of(XMLDocument& doc) {
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

void add_topics(XMLElement* parent, const char* name, const std::set<std::string>& topics) {
  if (topics.empty()) return;
  XMLElement* list = child(child(parent, name), "topics");
  for (const auto& t : topics) child(list, "topic", t);
}

}  // namespace

std::string governance_xml(const mf::config::TopicTable& table, StreamProtection streams, DomainRange domains) {
  XMLDocument doc;
  XMLElement* rule = child(child(root(doc, "http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd"),
                                 "domain_access_rules"),
                           "domain_rule");
  add_domains(rule, domains);
  // §9.4.1.2.4: a participant without an identity the identity CA signed is not let in, nor one without a grant.
  child(rule, "allow_unauthenticated_participants", "false");
  child(rule, "enable_join_access_control", "true");
  child(rule, "discovery_protection_kind", "ENCRYPT");
  child(rule, "liveliness_protection_kind", "ENCRYPT");
  // Every submessage is protected by its topic's rule already; a second pass over whole RTPS messages buys nothing.
  child(rule, "rtps_protection_kind", "NONE");
  XMLElement* rules = child(rule, "topic_access_rules");
  for (const auto& t : table.topic()) add_topic_rule(rules, t.name(), t.stream(), streams);
  add_topic_rule(rules, "*", false, streams);  // any other topic: nobody is granted it (permissions deny by default)
  return text_of(doc);
}

std::string permissions_xml(const mf::config::TopicTable& table, const std::vector<std::string>& identities,
                            const Validity& validity, DomainRange domains) {
  XMLDocument doc;
  XMLElement* permissions =
      child(root(doc, "http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd"), "permissions");
  for (const auto& identity : identities) {
    const TopicGrant topics = grant_for(table, role_of(identity));
    XMLElement* grant = child(permissions, "grant");
    grant->SetAttribute("name", identity.c_str());
    child(grant, "subject_name", subject_name(identity));
    XMLElement* valid = child(grant, "validity");
    child(valid, "not_before", validity.not_before);
    child(valid, "not_after", validity.not_after);
    XMLElement* allow = child(grant, "allow_rule");
    add_domains(allow, domains);
    add_topics(allow, "publish", topics.publish);
    add_topics(allow, "subscribe", topics.subscribe);
    child(grant, "default", "DENY");
  }
  return text_of(doc);
}

}  // namespace mf::security
