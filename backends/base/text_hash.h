#pragma once
// FNV-1a 64 of a text, as 16 hex digits: the key of a run config, a DAG node or a store. Not
// cryptographic; a fingerprint that changes with every byte.
#include <cstdint>
#include <cstdio>
#include <string>

namespace cmerl {

inline std::string Fnv1aHex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace cmerl
