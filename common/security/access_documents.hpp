#pragma once
// The DDS Security governance and permissions documents (OMG DDS Security 1.1, §9.4.1.2 and §9.4.1.3), as Fast DDS
// 2.9's DDS:Access:Permissions plugin reads them, generated from the topic table (access_roles.hpp). Unsigned XML:
// tools/security/magfloor-certs signs both with the permissions CA (S/MIME).
#include <string>
#include <vector>

#include "common/config/topic_table.pb.h"

namespace mf::security {

// How the 1 kHz streams (TopicEntry::stream) are protected: kEncrypt (AES-GCM: nobody reads them) or kSign (GMAC:
// nobody forges them, anyone on the wire reads them). Every other topic, discovery and liveliness are encrypted.
enum class StreamProtection { kEncrypt, kSign };
StreamProtection parse_stream_protection(const std::string& text);  // "encrypt" or "sign"; throws SecurityError

struct DomainRange {
  uint32_t min = 0;
  uint32_t max = 232;  // every domain Fast DDS can number
};

std::string governance_xml(const mf::config::TopicTable& table, StreamProtection streams, DomainRange domains = {});

struct Validity {
  std::string not_before;  // xs:dateTime, UTC: "2026-12-24T00:00:00"
  std::string not_after;
};

// One grant per identity (role_of() decides it; throws SecurityError for a name that is not an identity), deny by
// default.
std::string permissions_xml(const mf::config::TopicTable& table, const std::vector<std::string>& identities,
                            const Validity& validity, DomainRange domains = {});

}  // namespace mf::security
