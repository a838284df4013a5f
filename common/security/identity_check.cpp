#include "common/security/identity_check.hpp"

#include <fnmatch.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <tinyxml2.h>

#include "common/security/access_roles.hpp"

namespace mf::security {

SecurityFiles files_in(const std::string& dir, const std::string& identity) {
  const std::filesystem::path d(dir);
  const std::filesystem::path own = d / "identities" / identity_folder(identity);
  SecurityFiles f;
  f.identity_ca = (d / "ca" / "identity_ca.pem").string();
  f.permissions_ca = (d / "ca" / "permissions_ca.pem").string();
  f.governance = (d / "governance.p7s").string();
  f.permissions = (d / "permissions.p7s").string();
  f.certificate = (own / "cert.pem").string();
  f.private_key = (own / "key.pem").string();
  if (std::filesystem::exists(d / "identity_crl.pem")) f.crl = (d / "identity_crl.pem").string();
  return f;
}

namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Crl = std::unique_ptr<X509_CRL, Deleter<X509_CRL, X509_CRL_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreContext = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

[[noreturn]] void refuse(const std::string& file, const std::string& reason) {
  throw SecurityError(file + ": " + reason);
}

std::string openssl_error() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return "no detail from OpenSSL";
  char text[256];
  ERR_error_string_n(code, text, sizeof text);
  return text;
}

Bio open_file(const std::string& file) {
  if (file.empty()) throw SecurityError("a security file's path is empty");
  Bio bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) refuse(file, std::string("cannot be read (") + std::strerror(errno) + ")");
  return bio;
}

Cert load_certificate(const std::string& file) {
  Bio bio = open_file(file);
  Cert cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) refuse(file, "is not a PEM certificate (" + openssl_error() + ")");
  return cert;
}

std::string time_text(const ASN1_TIME* t) {
  Bio bio(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(bio.get(), t);
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

void check_dates(const std::string& file, const X509* cert, const std::string& what, int64_t now_s) {
  time_t now = static_cast<time_t>(now_s);
  if (X509_cmp_time(X509_get0_notAfter(cert), &now) < 0)
    refuse(file, what + " expired on " + time_text(X509_get0_notAfter(cert)));
  if (X509_cmp_time(X509_get0_notBefore(cert), &now) > 0)
    refuse(file, what + " is not valid before " + time_text(X509_get0_notBefore(cert)));
}

Store store_of(const X509* ca, const std::string& crl_file) {
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), const_cast<X509*>(ca));
  if (!crl_file.empty()) {
    Bio bio = open_file(crl_file);
    Crl crl(PEM_read_bio_X509_CRL(bio.get(), nullptr, nullptr, nullptr));
    if (!crl) refuse(crl_file, "is not a PEM revocation list (" + openssl_error() + ")");
    X509_STORE_add_crl(store.get(), crl.get());
    X509_STORE_set_flags(store.get(), X509_V_FLAG_CRL_CHECK);
  }
  return store;
}

void check_issued_by(const SecurityFiles& f, X509* cert, const X509* ca, int64_t now_s) {
  Store store = store_of(ca, f.crl);
  StoreContext ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr);
  X509_VERIFY_PARAM_set_time(X509_STORE_CTX_get0_param(ctx.get()), static_cast<time_t>(now_s));
  if (X509_verify_cert(ctx.get()) == 1) return;
  const int error = X509_STORE_CTX_get_error(ctx.get());
  if (error == X509_V_ERR_CERT_REVOKED) refuse(f.certificate, "is revoked (listed in " + f.crl + ")");
  refuse(f.certificate, std::string("is not accepted by the identity CA ") + f.identity_ca + " (" +
                            X509_verify_cert_error_string(error) + ")");
}

void check_private_key(const std::string& file, const std::string& cert_file, X509* cert) {
  struct stat st{};
  if (::stat(file.c_str(), &st) == 0 && (st.st_mode & 0077) != 0)
    refuse(file, "is readable by others (mode " + [&] {
      std::ostringstream o;
      o << std::oct << (st.st_mode & 0777);
      return o.str();
    }() + "): chmod 0600 it");
  Bio bio = open_file(file);
  Key key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
  if (!key) refuse(file, "is not a PEM private key (" + openssl_error() + ")");
  if (X509_check_private_key(cert, key.get()) != 1) refuse(file, "is not the key of " + cert_file);
}

// The signed document's content, once its signature verifies against the permissions CA (as Fast DDS checks it).
std::string verified_content(const std::string& file, const X509* permissions_ca) {
  Bio bio = open_file(file);
  BIO* content = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(bio.get(), &content));
  Bio content_owner(content);
  if (!p7) refuse(file, "is not an S/MIME signed document (" + openssl_error() + ")");
  Store store = store_of(permissions_ca, "");
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1)
    refuse(file, "its signature does not verify against the permissions CA (" + openssl_error() +
                     "): changed after signing, or signed by another CA");
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

std::string subject_of(X509* cert) {
  Bio bio(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

// "2026-12-24T00:00:00" (UTC) as seconds since the epoch.
int64_t parse_datetime(const std::string& text, const std::string& file) {
  std::tm tm{};
  std::istringstream in(text);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  if (in.fail()) refuse(file, "a grant's validity '" + text + "' is not YYYY-MM-DDThh:mm:ss");
  return static_cast<int64_t>(timegm(&tm));
}

std::vector<std::string> topics_under(tinyxml2::XMLElement* rule, const char* name) {
  std::vector<std::string> topics;
  for (auto* criteria = rule->FirstChildElement(name); criteria; criteria = criteria->NextSiblingElement(name))
    for (auto* list = criteria->FirstChildElement("topics"); list; list = list->NextSiblingElement("topics"))
      for (auto* t = list->FirstChildElement("topic"); t; t = t->NextSiblingElement("topic"))
        if (t->GetText()) topics.emplace_back(t->GetText());
  return topics;
}

VerifiedGrant grant_in(const std::string& xml, const std::string& file, const std::string& identity, int64_t now_s) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    refuse(file, std::string("is not XML (") + doc.ErrorStr() + ")");
  auto* permissions = doc.RootElement() ? doc.RootElement()->FirstChildElement("permissions") : nullptr;
  if (!permissions) refuse(file, "has no <dds><permissions>");
  const std::string subject = subject_name(identity);
  for (auto* grant = permissions->FirstChildElement("grant"); grant; grant = grant->NextSiblingElement("grant")) {
    auto* name = grant->FirstChildElement("subject_name");
    if (!name || !name->GetText() || subject != name->GetText()) continue;
    auto* validity = grant->FirstChildElement("validity");
    auto* before = validity ? validity->FirstChildElement("not_before") : nullptr;
    auto* after = validity ? validity->FirstChildElement("not_after") : nullptr;
    if (!before || !after || !before->GetText() || !after->GetText())
      refuse(file, "the grant for " + subject + " has no validity");
    if (now_s < parse_datetime(before->GetText(), file) || now_s > parse_datetime(after->GetText(), file))
      refuse(file, "the grant for " + subject + " is valid only from " + before->GetText() + " to " +
                       after->GetText() + " (UTC)");
    VerifiedGrant g{identity, {}, {}};
    for (auto* rule = grant->FirstChildElement("allow_rule"); rule; rule = rule->NextSiblingElement("allow_rule")) {
      for (auto& t : topics_under(rule, "publish")) g.publish.push_back(t);
      for (auto& t : topics_under(rule, "subscribe")) g.subscribe.push_back(t);
    }
    return g;
  }
  refuse(file, "grants nothing to " + subject + " (magfloor-certs issue " + identity + ")");
}

bool matches_any(const std::vector<std::string>& patterns, const std::string& topic) {
  return std::any_of(patterns.begin(), patterns.end(),
                     [&](const std::string& p) { return ::fnmatch(p.c_str(), topic.c_str(), 0) == 0; });
}

}  // namespace

bool VerifiedGrant::may_publish(const std::string& topic) const { return matches_any(publish, topic); }
bool VerifiedGrant::may_subscribe(const std::string& topic) const { return matches_any(subscribe, topic); }

VerifiedGrant verify_identity(const SecurityFiles& f, const std::string& identity, int64_t now_s) {
  role_of(identity);  // throws for a name that is no identity
  const Cert identity_ca = load_certificate(f.identity_ca);
  check_dates(f.identity_ca, identity_ca.get(), "the identity CA", now_s);
  const Cert permissions_ca = load_certificate(f.permissions_ca);
  check_dates(f.permissions_ca, permissions_ca.get(), "the permissions CA", now_s);
  const Cert cert = load_certificate(f.certificate);
  check_dates(f.certificate, cert.get(), "the certificate of " + identity, now_s);
  if (subject_of(cert.get()) != subject_name(identity))
    refuse(f.certificate, "is the certificate of " + subject_of(cert.get()) + ", not of " + subject_name(identity));
  check_issued_by(f, cert.get(), identity_ca.get(), now_s);
  check_private_key(f.private_key, f.certificate, cert.get());
  verified_content(f.governance, permissions_ca.get());
  return grant_in(verified_content(f.permissions, permissions_ca.get()), f.permissions, identity, now_s);
}

std::string refusal(const VerifiedGrant& grant, const std::string& topic, bool publish,
                    const std::string& permissions) {
  const bool allowed = publish ? grant.may_publish(topic) : grant.may_subscribe(topic);
  if (allowed) return "";
  return permissions + " does not let " + grant.identity + " " + (publish ? "publish " : "subscribe to ") + topic +
         " (deploy/topics.textproto names the roles that may; re-sign with magfloor-certs sign)";
}

}  // namespace mf::security
