#pragma once
// Plots are drawn by gnuplot (Debian's gnuplot-nox): we write a data file and a script,
// and run gnuplot on them. The terminal follows the output file's extension.

#include <string>
#include <vector>

namespace bikeofc::cli {

/// "pngcairo ..." or "svg ..." for the file name's extension.
/// @throws UsageError for any other extension.
std::string gnuplot_terminal(const std::string& output_file, int width, int height);

/// Runs `gnuplot script_file`. @throws std::runtime_error with gnuplot's exit status if it fails
/// or is not installed.
void run_gnuplot(const std::string& script_file);

/// Escapes the characters of gnuplot's enhanced text mode (_ ^ { } @ & ~) so that names such
/// as "delay_compensation" print as written in titles, labels and legends (then quote it).
std::string gnuplot_plain(const std::string& text);
/// Quotes a string for a gnuplot script (single quotes, doubled inside).
std::string gnuplot_quote(const std::string& text);
/// Lines of text (a title and its subtitles) as one gnuplot string expression, each line
/// escaped as gnuplot_plain and quoted, joined by newlines; a line longer than 90 characters
/// is broken after its last ", " that fits (a 900-pixel figure's title holds about 95).
std::string gnuplot_lines(const std::vector<std::string>& lines);
/// A value for a gnuplot data file: 10 significant digits, or NaN (a missing value, which
/// gnuplot skips) for a non-finite one.
std::string gnuplot_number(double value);

}  // namespace bikeofc::cli
