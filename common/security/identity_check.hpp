#pragma once
// A participant's own security files, checked before it joins the domain (issue 20): Fast DDS's plugins refuse a bad
// identity too, but say only that the participant could not be created. Here every refusal names the file and the
// reason: missing, not PEM, expired, not yet valid, not signed by the identity CA, revoked, a key that is not the
// certificate's, a document whose signature does not verify against the permissions CA, no grant for the subject,
// a grant out of date. Uses OpenSSL (libcrypto) as Fast DDS's PKI-DH does; no DDS here.
#include <cstdint>
#include <string>
#include <vector>

#include "common/security/security_error.hpp"

namespace mf::security {

// The files of one identity, laid out as tools/security/magfloor-certs makes them in a security directory.
struct SecurityFiles {
  std::string identity_ca;     // PEM: signs every participant's certificate
  std::string permissions_ca;  // PEM: signs the governance and permissions documents
  std::string governance;      // S/MIME
  std::string permissions;     // S/MIME
  std::string certificate;     // PEM: this identity's
  std::string private_key;     // PEM: this identity's (0600)
  std::string crl;             // PEM: the identity CA's revocation list; empty: none
};

// DIR/ca/identity_ca.pem, DIR/ca/permissions_ca.pem, DIR/governance.p7s, DIR/permissions.p7s,
// DIR/identities/<identity_folder>/{cert,key}.pem, and DIR/identity_crl.pem when it exists.
SecurityFiles files_in(const std::string& dir, const std::string& identity);

// The grant the verified permissions give this identity, as topic expressions (fnmatch patterns, as Fast DDS
// matches them).
struct VerifiedGrant {
  std::string identity;
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
  bool may_publish(const std::string& topic) const;
  bool may_subscribe(const std::string& topic) const;
};

// Checks everything above at `now_s` (seconds since the epoch); throws SecurityError with the file and the reason.
VerifiedGrant verify_identity(const SecurityFiles& files, const std::string& identity, int64_t now_s);

// Why this grant lets `identity` not publish (or subscribe to) `topic`, for the error of a writer Fast DDS refused.
std::string refusal(const VerifiedGrant& grant, const std::string& topic, bool publish, const std::string& permissions);

}  // namespace mf::security
