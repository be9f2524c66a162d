#pragma once
// `bikeofc dashboard` in a child process (killed with its owner), and the URL it prints
// (also into the log of `bikeofc-coordinator --http`, whose child it is there).

#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bikeofc/protocol/child_process.hpp"

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The port of the first "dashboard: http://127.0.0.1:PORT/" line in the log at `log_path`,
/// waiting up to 15 s for it while `process` runs. @throws std::runtime_error with the log.
inline int wait_for_dashboard_port(const std::string& log_path,
                                   bikeofc::protocol::ChildProcess& process) {
  const std::regex printed(R"(dashboard: http://127\.0\.0\.1:(\d+)/)");
  for (int i = 0; i < 300; ++i) {
    std::smatch match;
    const std::string text = read_text(log_path);
    if (std::regex_search(text, match, printed)) return std::stoi(match[1]);
    if (!process.running()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  throw std::runtime_error("no dashboard URL in " + log_path + ":\n" + read_text(log_path));
}

struct DashboardProcess {
  /// Starts `bikeofc dashboard ARGS --port 0` logging to `log_path`; waits for its URL.
  DashboardProcess(const std::vector<std::string>& args, const std::string& log_path,
                   const std::vector<std::string>& environment = {})
      : log(log_path),
        process(command(args), log_path, environment),
        port(wait_for_dashboard_port(log_path, process)),
        url("http://127.0.0.1:" + std::to_string(port) + "/") {}

  static std::vector<std::string> command(const std::vector<std::string>& args) {
    std::vector<std::string> argv{BIKEOFC_TEST_CLI, "dashboard"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--port", "0"});
    return argv;
  }

  std::string log;
  bikeofc::protocol::ChildProcess process;
  int port = 0;
  std::string url;
};
