magfloor_library(magfloor_security
  SOURCES access_roles.cpp access_documents.cpp identity_check.cpp security_dir.cpp
  DEPS magfloor_config_proto OpenSSL::Crypto tinyxml2::tinyxml2)
magfloor_gtest(security_test SOURCES tests/access_roles_test.cpp tests/access_documents_test.cpp
  tests/identity_check_test.cpp tests/security_dir_test.cpp DEPS magfloor_security magfloor_config)
add_dependencies(security_test magfloor-security)  # its identities are made by tools/security/magfloor-certs
