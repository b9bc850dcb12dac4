#pragma once
// Where a participant joins: the DDS domain and, with DDS Security, the directory made by
// `gondola security init` and the identity (a process's name, or a ground role) it speaks as.
#include <string>

namespace gondola::dds {

struct Security {
  std::string dir;       // empty: security off
  std::string identity;  // a subdirectory of dir/identities
  bool on() const { return !dir.empty(); }
};

struct Domain {
  Domain(int id_ = 0, Security security_ = {}) : id(id_), security(std::move(security_)) {}  // NOLINT: from a plain id
  int id;
  Security security;
};

}  // namespace gondola::dds
