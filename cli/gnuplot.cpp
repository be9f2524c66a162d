#include "gnuplot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <tuple>

#include "commands.hpp"

namespace bikeofc::cli {

void add_figure_options(CLI::App& command, FigureOptions& options) {
  command
      .add_option_function<std::string>(
          "--size",
          [&options](const std::string& text) {
            int width = 0, height = 0;
            char separator = 0, rest = 0;
            if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &separator, &height, &rest) != 3 ||
                (separator != 'x' && separator != 'X') || width < 100 || height < 100 ||
                width > 10000 || height > 10000) {
              throw CLI::ValidationError("--size", text +
                                                       ": expected WxH in pixels, each in "
                                                       "[100, 10000], e.g. 1200x900");
            }
            options.size = std::pair{width, height};
          },
          "Figure size WxH in pixels (PDF: at 100 pixels per inch)")
      ->type_name("WxH");
  command.add_option("--font-size", options.font_size, "Base text size in points")
      ->check(CLI::Range(4.0, 48.0))
      ->capture_default_str();
  command.add_flag("--keep-script", options.keep_script,
                   "Leave the gnuplot script (FILE.gp) and its data (FILE.*dat) beside the figure");
}

std::string gnuplot_terminal(const std::string& output_file, int width, int height,
                             const FigureOptions& options) {
  auto ends_with = [&](const std::string& suffix) {
    return output_file.size() >= suffix.size() &&
           output_file.compare(output_file.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (options.size) std::tie(width, height) = *options.size;
  char font[64];
  std::snprintf(font, sizeof font, " enhanced font 'DejaVu Sans,%g'", options.font_size);
  const std::string pixels = " size " + std::to_string(width) + "," + std::to_string(height);
  if (ends_with(".png")) return "pngcairo" + std::string(font) + pixels;
  if (ends_with(".svg")) return "svg" + std::string(font) + pixels + " background '#ffffff'";
  if (ends_with(".pdf")) {
    char inches[64];
    std::snprintf(inches, sizeof inches, " size %gin,%gin", width / 100.0, height / 100.0);
    return "pdfcairo" + std::string(font) + inches;
  }
  throw UsageError("--out " + output_file + ": must end in .png, .pdf or .svg");
}

std::string gnuplot_font(const FigureOptions& options, double scale) {
  char text[32];
  std::snprintf(text, sizeof text, " font ',%g'", std::round(options.font_size * scale * 2) / 2);
  return text;
}

std::string series_style(std::size_t index) {
  // Colour-blind-safe first (Okabe-Ito), then six more that stay apart from them.
  static constexpr const char* colours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                            "#e69f00", "#56b4e9", "#000000", "#8c564b",
                                            "#7f7f7f", "#bcbd22", "#9467bd", "#d62728"};
  // Filled circle, square, triangles up and down, diamond, pentagon, then their open forms.
  static constexpr int markers[] = {7, 5, 9, 11, 13, 15, 6, 4, 8, 10, 12, 14};
  constexpr std::size_t n = std::size(colours);
  return std::string("lc rgb '") + colours[index % n] + "' pt " +
         std::to_string(markers[(index + index / n) % n]);
}

void run_gnuplot(const std::string& script_file, const std::vector<std::string>& data_files,
                 const FigureOptions& options) {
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
  if (options.keep_script) return;
  std::filesystem::remove(script_file);
  for (const std::string& data : data_files) std::filesystem::remove(data);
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

std::size_t title_width(int width, const FigureOptions& options, double scale) {
  if (options.size) width = options.size->first;
  return static_cast<std::size_t>(width / (0.75 * options.font_size * scale));
}

std::string gnuplot_lines(const std::vector<std::string>& lines, std::size_t width) {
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
