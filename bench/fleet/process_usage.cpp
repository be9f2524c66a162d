#include "process_usage.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

namespace bikeofc::bench {

std::optional<ProcessUsage> process_usage(pid_t pid) {
  const std::string dir = "/proc/" + std::to_string(pid);
  std::ifstream stat(dir + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return std::nullopt;
  // Fields after the command name (which may hold spaces, so start after its ')'): state is
  // field 3, utime and stime fields 14 and 15, in clock ticks.
  std::istringstream fields(line.substr(line.rfind(')') + 2));
  std::string field;
  double utime = 0, stime = 0;
  for (int number = 3; number <= 15 && fields >> field; ++number) {
    if (number == 14) utime = std::stod(field);
    if (number == 15) stime = std::stod(field);
  }
  ProcessUsage usage;
  usage.cpu_seconds = (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
  std::ifstream status(dir + "/status");
  while (std::getline(status, line)) {
    const auto kib = [&](const char* name) {
      return std::stod(line.substr(std::string(name).size())) / 1024.0;
    };
    if (line.rfind("VmRSS:", 0) == 0) usage.resident_mib = kib("VmRSS:");
    if (line.rfind("VmHWM:", 0) == 0) usage.peak_resident_mib = kib("VmHWM:");
  }
  return usage;
}

}  // namespace bikeofc::bench
