#include "gnuplot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "commands.hpp"

namespace bikeofc::cli {

std::string gnuplot_terminal(const std::string& output_file, int width, int height) {
  auto ends_with = [&](const std::string& suffix) {
    return output_file.size() >= suffix.size() &&
           output_file.compare(output_file.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  const std::string size = " size " + std::to_string(width) + "," + std::to_string(height);
  if (ends_with(".png")) return "pngcairo enhanced font 'DejaVu Sans,10'" + size;
  if (ends_with(".svg")) return "svg enhanced font 'DejaVu Sans,10'" + size;
  throw UsageError("--out " + output_file + ": must end in .png or .svg");
}

void run_gnuplot(const std::string& script_file) {
  // Spawned directly, not through a shell: file names need no shell quoting.
  std::string program = "gnuplot";
  std::string argument = script_file;
  char* argv[] = {program.data(), argument.data(), nullptr};
  pid_t child = 0;
  int status = 0;
  const bool started = posix_spawnp(&child, "gnuplot", nullptr, nullptr, argv, environ) == 0;
  if (!started || waitpid(child, &status, 0) != child || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    throw std::runtime_error("gnuplot failed on " + script_file +
                             " (is gnuplot-nox installed? scripts/setup installs it)");
  }
}

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

std::string gnuplot_plain(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~')
      out += '\\';
    out += c;
  }
  return out;
}

std::string gnuplot_lines(const std::vector<std::string>& lines) {
  constexpr std::size_t width = 90;
  std::vector<std::string> broken;
  for (std::string line : lines) {
    while (line.size() > width) {
      const std::size_t comma = line.rfind(", ", width);
      if (comma == std::string::npos || comma == 0) break;
      broken.push_back(line.substr(0, comma + 1));
      line = line.substr(comma + 2);
    }
    broken.push_back(line);
  }
  std::string expression;
  for (const std::string& line : broken)
    expression += (expression.empty() ? "" : ".\"\\n\".") + gnuplot_quote(gnuplot_plain(line));
  return expression;
}

std::string gnuplot_number(double value) {
  if (!std::isfinite(value)) return "NaN";
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

}  // namespace bikeofc::cli
