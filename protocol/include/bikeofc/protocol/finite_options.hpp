#pragma once
// One rule for every numeric option of every program (bikeofc, bikeofc-coordinator,
// bikeofc-worker): a number must be finite. CLI11 reads "nan", "inf" and "1e999" into a
// double, and its Range lets NaN through (every comparison with NaN is false): `--timeout nan`
// waited "within -922 s", `--deadline-factor nan` quarantined every worker. Header-only, like
// deployment_options.hpp: for programs that link CLI11.

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace bikeofc::protocol {

/// Adds to every floating-point option of `app` and its subcommands (CLI11 type FLOAT, also in
/// lists) a check that refuses a value that is not a finite number, naming the option's
/// allowed values (exit 2 as any other bad option). Call once every option is added.
inline void refuse_non_finite_numbers(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();  // "FLOAT:FLOAT in [0.1 - 86400]"
    if (type.find("FLOAT") == std::string::npos) continue;
    const auto colon = type.find(':');
    const std::string allowed =
        colon == std::string::npos ? "a finite number" : type.substr(colon + 1);
    option->check(CLI::Validator(
        [allowed](std::string& input) -> std::string {
          std::size_t used = 0;
          double value = 0;
          try {
            value = std::stod(input, &used);
          } catch (const std::out_of_range&) {
            return "Value " + input + " is not a finite number (allowed: " + allowed + ")";
          } catch (const std::exception&) {
            return {};  // not a number at all: CLI11's own conversion says so
          }
          if (!std::isfinite(value))
            return "Value " + input + " is not a finite number (allowed: " + allowed + ")";
          return {};
        },
        "", "finite"));
  }
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; }))
    refuse_non_finite_numbers(*command);
}

}  // namespace bikeofc::protocol
