#include "bikeofc/protocol/process_identity.hpp"

#include <unistd.h>

#include <random>

namespace bikeofc::protocol {

std::string host_name() {
  char buffer[256] = {};
  if (gethostname(buffer, sizeof buffer - 1) != 0 || buffer[0] == '\0') return "localhost";
  return buffer;
}

std::string process_name() { return host_name() + ":" + std::to_string(getpid()); }

std::string random_hex(int digits) {
  static constexpr char hex[] = "0123456789abcdef";
  std::random_device device;
  std::string text;
  for (int i = 0; i < digits; ++i) text += hex[device() % 16];
  return text;
}

}  // namespace bikeofc::protocol
