#pragma once
// Runs the real `bikeofc` binary with arguments, as a user's shell would.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <stdexcept>
#include <string>

struct Output {
  int exit_code;
  std::string text;  // stdout and stderr
};

/// A shell command line's exit code and output.
inline Output run_shell(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("popen failed");
  std::string text;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;)
    text.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

inline Output run_bikeofc(const std::string& arguments) {
  return run_shell(std::string(BIKEOFC_TEST_CLI) + " " + arguments);
}

/// Any of the programs, with no input (a service must not wait for a terminal).
inline Output run_program(const std::string& program, const std::string& arguments) {
  return run_shell(program + " " + arguments + " </dev/null");
}
