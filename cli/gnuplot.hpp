#pragma once
// Plots are drawn by gnuplot (Debian's gnuplot-nox): we write a data file and a script,
// and run gnuplot on them. The terminal follows the output file's extension: pngcairo,
// pdfcairo or svg; every figure takes --size, --font-size and --keep-script.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace bikeofc::cli {

/// What a user may set on any figure.
struct FigureOptions {
  std::optional<std::pair<int, int>> size;  // --size WxH in pixels (PDF at 100 pixels per inch)
  double font_size = 10.0;                  // --font-size: the base text size in points
  bool keep_script = false;                 // --keep-script: leave the .gp script and data
};

/// Adds --size, --font-size and --keep-script to a command that draws a figure.
void add_figure_options(CLI::App& command, FigureOptions& options);

/// "pngcairo ...", "pdfcairo ..." or "svg ..." for the file name's extension, at the given
/// size unless the options set one. @throws UsageError for any other extension.
std::string gnuplot_terminal(const std::string& output_file, int width, int height,
                             const FigureOptions& options);

/// " font ',N'": text `scale` times the base size (titles are larger than tick labels).
std::string gnuplot_font(const FigureOptions& options, double scale);

/// The style of series `index` of a figure: a colour and a marker ("lc rgb '#...' pt N"),
/// twelve distinct colours and, past them, other markers, so that no two of the first 144
/// series look alike.
std::string series_style(std::size_t index);

/// Runs `gnuplot script_file`, then removes it and `data_files` unless the options keep them.
/// @throws std::runtime_error with gnuplot's exit status if it fails or is not installed.
void run_gnuplot(const std::string& script_file, const std::vector<std::string>& data_files,
                 const FigureOptions& options);

/// Escapes the characters of gnuplot's enhanced text mode (_ ^ { } @ & ~) so that names such
/// as "delay_compensation" print as written in titles, labels and legends (then quote it).
std::string gnuplot_plain(const std::string& text);
/// Quotes a string for a gnuplot script (single quotes, doubled inside).
std::string gnuplot_quote(const std::string& text);
/// Lines of text (a title and its subtitles) as one gnuplot string expression, each line
/// escaped as gnuplot_plain and quoted, joined by newlines; a line longer than `width`
/// characters is broken after its last ", " that fits.
std::string gnuplot_lines(const std::vector<std::string>& lines, std::size_t width);
/// The characters of text `scale` times the base size that fit across a figure `width`
/// pixels wide (or as wide as --size says): DejaVu Sans averages 0.6 em, with a margin.
std::size_t title_width(int width, const FigureOptions& options, double scale);
/// A value for a gnuplot data file: 10 significant digits, or NaN (a missing value, which
/// gnuplot skips) for a non-finite one.
std::string gnuplot_number(double value);

}  // namespace bikeofc::cli
