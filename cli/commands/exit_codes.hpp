#pragma once
// The exit codes of every `bikeofc` command, spelled once: main maps each kind of error to
// one of them, a command that finishes without an error may ask for another through
// exit_status(), and `bikeofc --help` (so the man page) prints this table for users.

#include <array>
#include <string>

namespace bikeofc::cli {

enum class ExitCode : int {
  ok = 0,
  failure = 1,
  usage = 2,
  interrupted = 130,  // 128 + SIGINT, as shells report it
};

struct ExitCodeMeaning {
  ExitCode code;
  const char* meaning;
};

inline constexpr std::array kExitCodes{
    ExitCodeMeaning{ExitCode::ok, "success"},
    ExitCodeMeaning{ExitCode::failure,
                    "failure: an experiment failed or was cancelled, a service could not be "
                    "reached, a file could not be read or written"},
    ExitCodeMeaning{ExitCode::usage,
                    "bad usage or bad input: an unknown command or option, a value out of "
                    "range, an invalid spec, an experiment id that does not exist"},
    ExitCodeMeaning{ExitCode::interrupted,
                    "interrupted (SIGINT or SIGTERM); `bikeofc run` continues where it stopped"},
};

/// The table above as text, for the help's footer.
std::string exit_code_table();

/// Exit status that a subcommand asks main to return (set by the callback; default ok).
ExitCode& exit_status();

}  // namespace bikeofc::cli
