#include "bikeofc/protocol/child_process.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <utility>

extern char** environ;

namespace bikeofc::protocol {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& log_path,
                           const std::vector<std::string>& extra_environment,
                           int parent_death_signal) {
  if (argv.empty()) throw std::invalid_argument("ChildProcess: empty argv");
  std::vector<char*> arguments;
  for (const std::string& argument : argv) arguments.push_back(const_cast<char*>(argument.c_str()));
  arguments.push_back(nullptr);
  std::vector<char*> environment;
  for (char** entry = environ; *entry; ++entry) {
    const std::string_view current(*entry);
    bool overridden = false;
    for (const std::string& extra : extra_environment) {
      const auto name = extra.substr(0, extra.find('=') + 1);
      if (current.substr(0, name.size()) == name) overridden = true;
    }
    if (!overridden) environment.push_back(*entry);
  }
  for (const std::string& extra : extra_environment)
    environment.push_back(const_cast<char*>(extra.c_str()));
  environment.push_back(nullptr);

  // fork + execve rather than posix_spawn, to set the parent-death signal in the child:
  // a child must not outlive an owner that was killed without running its destructors.
  const pid_t parent = getpid();
  const char* log = log_path.empty() ? nullptr : log_path.c_str();
  // The child runs in a process group of its own, so that what a terminal sends to its
  // foreground group (Ctrl-C's SIGINT, Ctrl-\'s SIGQUIT) reaches only the owner, which then
  // stops its children in order (`bikeofc run`: the services must outlive its last status
  // request). Those signals stay blocked from fork until the child has left the group; the
  // child discards any that arrived meanwhile (they were meant for the old group).
  sigset_t terminal_signals;
  sigset_t previous_mask;
  sigemptyset(&terminal_signals);
  sigaddset(&terminal_signals, SIGINT);
  sigaddset(&terminal_signals, SIGQUIT);
  pthread_sigmask(SIG_BLOCK, &terminal_signals, &previous_mask);
  const pid_t pid = fork();
  if (pid < 0) {
    const int error = errno;
    pthread_sigmask(SIG_SETMASK, &previous_mask, nullptr);
    throw std::runtime_error("cannot start " + argv[0] + ": fork: " + std::strerror(error));
  }
  if (pid == 0) {  // the child: async-signal-safe calls only
    setpgid(0, 0);
    struct sigaction discard {};
    discard.sa_handler = SIG_IGN;
    struct sigaction standard {};
    standard.sa_handler = SIG_DFL;
    for (const int signal_number : {SIGINT, SIGQUIT}) {
      sigaction(signal_number, &discard, nullptr);  // drops a pending one
      sigaction(signal_number, &standard, nullptr);
    }
    pthread_sigmask(SIG_SETMASK, &previous_mask, nullptr);
    prctl(PR_SET_PDEATHSIG, parent_death_signal);
    if (getppid() != parent) _exit(127);  // the owner died before prctl took effect
    const int in = ::open("/dev/null", O_RDONLY);
    if (in >= 0) dup2(in, STDIN_FILENO);
    if (log) {
      const int out = ::open(log, O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (out < 0) _exit(127);
      dup2(out, STDOUT_FILENO);
      dup2(out, STDERR_FILENO);
    }
    execve(arguments[0], arguments.data(), environment.data());
    _exit(127);
  }
  setpgid(pid, pid);  // as the child does: whichever runs first, the group exists before exec
  pthread_sigmask(SIG_SETMASK, &previous_mask, nullptr);
  pid_ = pid;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && running()) kill_now();
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)),
      exit_code_(std::exchange(other.exit_code_, std::nullopt)) {}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    if (pid_ > 0 && running()) kill_now();
    pid_ = std::exchange(other.pid_, -1);
    exit_code_ = std::exchange(other.exit_code_, std::nullopt);
  }
  return *this;
}

bool ChildProcess::reap(bool block) {
  if (pid_ <= 0 || exit_code_) return true;
  int status = 0;
  pid_t result;
  do {
    result = waitpid(pid_, &status, block ? 0 : WNOHANG);
  } while (result < 0 && errno == EINTR);
  if (result == 0) return false;
  if (result < 0) {
    exit_code_ = -1;  // not our child any more (reaped elsewhere)
    return true;
  }
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return true;
}

bool ChildProcess::running() { return pid_ > 0 && !reap(false); }

void ChildProcess::send_signal(int signal_number) const {
  if (pid_ > 0 && !exit_code_) ::kill(pid_, signal_number);
}

std::optional<int> ChildProcess::wait_for(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!reap(false)) {
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return exit_code_;
}

int ChildProcess::stop(std::chrono::milliseconds grace) {
  if (pid_ <= 0) return -1;
  send_signal(SIGTERM);
  if (auto code = wait_for(grace)) return *code;
  return kill_now();
}

int ChildProcess::kill_now() {
  if (pid_ <= 0) return -1;
  send_signal(SIGKILL);
  reap(true);
  return *exit_code_;
}

}  // namespace bikeofc::protocol
