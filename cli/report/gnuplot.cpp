#include "gnuplot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "table_format.hpp"
#include "usage_error.hpp"

namespace bikeofc::cli {

FigureSize parse_figure_size(const std::string& text) {
  if (text == "column") return {kColumnWidth, 0.0};
  if (text == "page") return {kPageWidth, 0.0};
  double width = 0, height = 0;
  char separator = 0;
  char unit[8] = {0};
  const int read = std::sscanf(text.c_str(), "%lf%c%lf%7s", &width, &separator, &height, unit);
  const std::string suffix = read == 4 ? unit : "";
  const bool shaped = (read == 3 || read == 4) && (separator == 'x' || separator == 'X');
  const bool pixels = suffix.empty() || suffix == "px";
  double per_inch = 0.0;
  if (suffix == "in") per_inch = 1.0;
  if (suffix == "cm") per_inch = 2.54;
  if (pixels) per_inch = 100.0;  // the range check only
  const double w = width / per_inch, h = height / per_inch;
  if (!shaped || per_inch == 0.0 || !(w >= 1.0 && w <= 40.0 && h >= 1.0 && h <= 40.0)) {
    throw CLI::ValidationError(
        "--size", text +
                      ": expected column (3.5 in wide), page (7.2 in), WxHin, WxHcm, or WxH in "
                      "pixels, each side from 1 to 40 in (100 to 4000 pixels; e.g. 3.5x3in, "
                      "17x12cm, 1200x900)");
  }
  return pixels ? FigureSize{width, height, true} : FigureSize{w, h, false};
}

void add_figure_options(CLI::App& command, FigureOptions& options) {
  command
      .add_option_function<std::string>(
          "--size",
          [&options](const std::string& text) {
            const FigureSize size = parse_figure_size(text);
            if (size.height == 0.0) {
              options.preset_width = size.width;
              options.size.reset();
            } else {
              options.size = size;
              options.preset_width.reset();
            }
          },
          "Printed size: column (3.5 in wide), page (7.2 in, the default), WxHin, WxHcm, or WxH "
          "in pixels at 100 per inch; text, lines and markers follow it")
      ->type_name("SIZE");
  command
      .add_option_function<double>(
          "--font-size", [&options](double size) { options.font_size = size; },
          "Base text size in points at the printed size (default: 7 pt at column width, 9 pt "
          "at page width)")
      ->check(CLI::Range(4.0, 48.0));
  command.add_flag("--caption", options.caption,
                   "Draw the caption (fixed parameters and conventions) under the figure; it is "
                   "always written beside it as FILE.txt");
  command.add_flag("--no-conventions{false}", options.conventions,
                   "Leave the modelling conventions out of the caption");
  command.add_flag("--keep-script", options.keep_script,
                   "Leave the gnuplot script (FILE.gp) and its data (FILE.*dat) beside the figure");
}

namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Pixels per inch of the raster outputs, and what the terminals take a point of text for:
// pngcairo renders text at 96 pixels per inch, svg's font-size is in pixels (CSS: 96 per
// inch), pdfcairo's in points.
constexpr double kPngPixelsPerInch = 150.0;
constexpr double kSvgPixelsPerInch = 96.0;

}  // namespace

/// The arguments of `set terminal` for `frame`'s size, text and lines.
std::string terminal_text(const std::string& output_file, const FigureFrame& frame);

FigureFrame figure_frame(const std::string& output_file, double width, double height,
                         const FigureOptions& options) {
  FigureFrame frame;
  const bool png = ends_with(output_file, ".png"), svg = ends_with(output_file, ".svg");
  if (options.size && options.size->pixels) {
    const double per_inch = png ? kPngPixelsPerInch : svg ? kSvgPixelsPerInch : 100.0;
    frame.size = {options.size->width / per_inch, options.size->height / per_inch, false};
  } else if (options.size) {
    frame.size = *options.size;
  } else {
    // The figure's own shape, at the preset's width; at column width a little taller, since
    // its text takes more of it.
    const double target = options.preset_width.value_or(kPageWidth);
    const double stretch = target < 5.0 ? 1.2 : 1.0;
    frame.size = {target, height / width * target * stretch, false};
  }
  frame.font = options.font_size.value_or(std::clamp(4.6 + 0.62 * frame.size.width, 7.0, 12.0));
  frame.line_scale = frame.font / 10.0;
  frame.marker_scale = frame.line_scale * (png ? kPngPixelsPerInch / 96.0 : 1.0);
  frame.terminal = terminal_text(output_file, frame);
  return frame;
}

namespace {

std::size_t caption_row_count(const FigureFrame& frame, const std::string& caption);

}  // namespace

FigureFrame with_caption_room(FigureFrame frame, const std::string& output_file,
                              const std::string& caption, const FigureOptions& options) {
  if (!options.caption || caption.empty() || options.size) return frame;
  const double rows = static_cast<double>(caption_row_count(frame, caption));
  frame.size.height += (rows + 0.6) * 1.25 * 0.85 * frame.font / 72.0;
  frame.terminal = terminal_text(output_file, frame);
  return frame;
}

std::string terminal_text(const std::string& output_file, const FigureFrame& frame) {
  const bool png = ends_with(output_file, ".png"), svg = ends_with(output_file, ".svg");
  char font[96];
  std::snprintf(font, sizeof font, " enhanced font 'DejaVu Sans,%g'", frame.font);
  char text[256];
  if (png) {
    std::snprintf(text, sizeof text, "pngcairo%s fontscale %g linewidth %g size %d,%d", font,
                  kPngPixelsPerInch / 96.0, frame.line_scale * kPngPixelsPerInch / 96.0,
                  static_cast<int>(std::lround(frame.size.width * kPngPixelsPerInch)),
                  static_cast<int>(std::lround(frame.size.height * kPngPixelsPerInch)));
  } else if (svg) {
    std::snprintf(text, sizeof text,
                  "svg%s fontscale %g linewidth %g size %d,%d background '#ffffff'", font,
                  kSvgPixelsPerInch / 72.0, frame.line_scale * kSvgPixelsPerInch / 96.0,
                  static_cast<int>(std::lround(frame.size.width * kSvgPixelsPerInch)),
                  static_cast<int>(std::lround(frame.size.height * kSvgPixelsPerInch)));
  } else if (ends_with(output_file, ".pdf")) {
    std::snprintf(text, sizeof text, "pdfcairo%s linewidth %g size %gin,%gin", font,
                  frame.line_scale, frame.size.width, frame.size.height);
  } else {
    throw UsageError("--out " + output_file + ": must end in .png, .pdf or .svg");
  }
  return text;
}

std::string gnuplot_preamble(const FigureFrame& frame, const std::string& output_file) {
  char points[96];
  // Markers a little smaller than gnuplot's default, so that error bars show beside them.
  std::snprintf(points, sizeof points, "S = %g\nset pointsize 0.8*S\n", frame.marker_scale);
  return "set terminal " + frame.terminal + "\nset output " + gnuplot_quote(output_file) + "\n" +
         points + "set errorbars small\n";
}

std::string gnuplot_font(const FigureFrame& frame, double scale) {
  char text[32];
  std::snprintf(text, sizeof text, " font ',%g'", std::round(frame.font * scale * 2) / 2);
  return text;
}

std::size_t title_width(const FigureFrame& frame, double scale, double fraction) {
  return static_cast<std::size_t>(fraction * frame.size.width * 72.0 / (0.62 * frame.font * scale) *
                                  0.95);
}

std::string figure_caption(const std::vector<std::string>& facts, const std::string& conventions,
                           const FigureOptions& options) {
  std::string caption;
  for (const std::string& fact : facts) {
    if (fact.empty()) continue;
    caption += (caption.empty() ? "" : "; ") + fact;
  }
  if (options.conventions && !conventions.empty())
    caption += (caption.empty() ? "" : "; ") + conventions;
  return caption;
}

void write_caption_file(const std::string& output_file, const std::string& caption) {
  std::ofstream file(output_file + ".txt");
  file << caption << "\n";
}

namespace {

std::vector<std::string> caption_rows(const FigureFrame& frame, const std::string& caption) {
  return wrap_text(caption, title_width(frame, 0.85));
}

std::size_t caption_row_count(const FigureFrame& frame, const std::string& caption) {
  return caption_rows(frame, caption).size();
}

}  // namespace

std::string caption_lines(const FigureFrame& frame, const std::string& caption,
                          const FigureOptions& options) {
  if (!options.caption || caption.empty()) return {};
  std::string commands;
  const std::vector<std::string> rows = caption_rows(frame, caption);
  const double row = 1.25 * 0.85 * frame.font / 72.0 / frame.size.height;  // [screen]
  for (std::size_t i = 0; i < rows.size(); ++i) {
    char at[96];
    std::snprintf(at, sizeof at, " at screen 0.01, screen %.4f left",
                  row * (static_cast<double>(rows.size() - i) - 0.4));
    commands += "set label " + std::to_string(900 + i) + " " +
                gnuplot_quote(gnuplot_plain(rows[i])) + at + gnuplot_font(frame, 0.85) + "\n";
  }
  return commands;
}

double caption_margin(const FigureFrame& frame, const std::string& caption,
                      const FigureOptions& options) {
  if (!options.caption || caption.empty()) return 0.0;
  const double rows = static_cast<double>(caption_rows(frame, caption).size());
  return (rows + 0.6) * 1.25 * 0.85 * frame.font / 72.0 / frame.size.height;
}

double axis_top(double data_high, const std::vector<double>& references) {
  double needed = std::isfinite(data_high) && data_high > 0 ? data_high * 1.04 : 0.0;
  for (const double reference : references) needed = std::max(needed, reference / 0.9);
  if (!(needed > 0)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(needed)));
  for (const double step : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (step * decade >= needed * (1 - 1e-12)) return step * decade;
  }
  return 10 * decade;
}

double tic_step(double span, int most_steps) {
  const double raw = span / std::max(most_steps, 1);
  if (!(raw > 0) || !std::isfinite(raw)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double step : {1.0, 2.0, 2.5, 5.0}) {
    if (step * decade >= raw * (1 - 1e-12)) return step * decade;
  }
  return 10 * decade;
}

std::string log_tics(const std::string& axis, double low, double high) {
  if (!(low > 0) || !(high > low)) return {};
  const bool dense = std::log10(high / low) < 3.0;
  std::string tics;
  const int first = static_cast<int>(std::floor(std::log10(low))) - 1;
  const int last = static_cast<int>(std::ceil(std::log10(high))) + 1;
  for (int k = first; k <= last; ++k) {
    for (const double m : dense ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double value = m * std::pow(10.0, k);
      if (value < low * 0.999 || value > high * 1.001) continue;
      char label[48];
      std::snprintf(label, sizeof label, "'%g' %.12g", value, value);
      tics += (tics.empty() ? "" : ", ") + std::string(label);
    }
  }
  if (tics.empty()) return {};
  return "set " + axis + "tics (" + tics + ")\nset m" + axis + "tics 10\n";
}

std::string series_colour(std::size_t index) {
  const std::string style = series_style(index);
  return style.substr(0, style.find(" pt "));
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

std::string gnuplot_lines(const std::vector<std::string>& lines, std::size_t width) {
  std::vector<std::string> broken;
  for (std::string line : lines) {
    while (line.size() > width) {
      // Between clauses first ("; "), then between items (", "), then between words.
      std::size_t cut = line.rfind("; ", width), skip = 2;
      if (cut == std::string::npos || cut == 0) cut = line.rfind(", ", width);
      if (cut == std::string::npos || cut == 0) {
        cut = line.rfind(' ', width);
        skip = 1;
      }
      if (cut == std::string::npos || cut == 0) break;
      broken.push_back(line.substr(0, cut + (skip == 2 ? 1 : 0)));
      line = line.substr(cut + skip);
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
