#include "exit_codes.hpp"

namespace bikeofc::cli {

std::string exit_code_table() {
  std::string text = "Exit status (every command):\n";
  for (const ExitCodeMeaning& entry : kExitCodes) {
    std::string code = std::to_string(static_cast<int>(entry.code));
    code.insert(0, 5 - code.size(), ' ');
    text += code + "  " + entry.meaning + "\n";
  }
  return text;
}

ExitCode& exit_status() {
  static ExitCode status = ExitCode::ok;
  return status;
}

}  // namespace bikeofc::cli
