// The hash of a spec's document (experiment_spec.hpp): FNV-1a over its canonical dump.

#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::spec {

std::string fnv1a_hex(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a 64-bit offset basis
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ULL;  // FNV prime
  }
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i) {
    out[static_cast<std::size_t>(i)] = kDigits[hash & 0xF];
    hash >>= 4;
  }
  return out;
}

std::string spec_hash(const nlohmann::json& document) { return fnv1a_hex(document.dump()); }

}  // namespace bikeofc::spec
