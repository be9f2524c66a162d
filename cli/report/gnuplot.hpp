#pragma once
// Plots are drawn by gnuplot (Debian's gnuplot-nox): we write a data file and a script,
// and run gnuplot on them. The terminal follows the output file's extension: pngcairo,
// pdfcairo or svg; every figure takes --size (inches, cm, or the column and page presets),
// --font-size, --caption, --no-conventions and --keep-script. Sizes are printed sizes: a
// figure goes into a paper at 100%, its text at --font-size points.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace bikeofc::cli {

/// A figure's size in inches.
struct FigureSize {
  double width = 0.0, height = 0.0;  // [in], or pixels where `pixels`
  bool pixels = false;               // --size WxH: the PNG's or SVG's own pixels (PDF: 100/in)
  bool operator==(const FigureSize&) const = default;
};

/// --size presets: a journal's single column and full page width (89 mm and 183 mm).
inline constexpr double kColumnWidth = 3.5;  // [in]
inline constexpr double kPageWidth = 7.2;    // [in]

/// What a user may set on any figure.
struct FigureOptions {
  // --size column|page|WxHin|WxHcm|WxH (pixels): the printed size. A preset
  // keeps the figure's own height to width ratio (taller at column width, where the text
  // takes more of it); unset, the figure is page wide.
  std::optional<FigureSize> size;
  std::optional<double> preset_width;  // column or page: the width, the height follows
  std::optional<double> font_size;     // --font-size [pt]; default: from the width (7 to 12 pt)
  bool caption = false;                // --caption: draw the caption line under the figure
  bool conventions = true;             // --no-conventions: leave them out of the caption
  bool keep_script = false;            // --keep-script: leave the .gp script and data
};

/// Adds --size, --font-size, --caption, --no-conventions and --keep-script to a command that
/// draws a figure.
void add_figure_options(CLI::App& command, FigureOptions& options);

/// "column", "page", "WxHin", "WxHcm" or "WxH" (pixels of a PNG or SVG; a PDF at 100 per inch)
/// as a size (a preset as its width with height 0). @throws CLI::ValidationError naming the forms
/// and ranges.
FigureSize parse_figure_size(const std::string& text);

/// How a figure is drawn: its printed size, its base text size, and the scale of its lines
/// and markers (they grow with the text, so that a column-wide figure keeps its error bars
/// visible under its markers).
struct FigureFrame {
  FigureSize size;            // [in] (never pixels)
  double font = 10.0;         // [pt] at the printed size
  double line_scale = 1.0;    // line widths and marker sizes, relative to a 10 pt figure
  double marker_scale = 1.0;  // line_scale in the terminal's own marker units
  std::string terminal;       // the arguments of `set terminal`
};

/// The frame of a figure whose own size is `width` x `height` inches at page width, for the
/// output's extension (pngcairo at 150 pixels per inch, pdfcairo, or svg at 96 pixels per
/// inch; the text in points at the printed size in each). @throws UsageError for any other
/// extension.
FigureFrame figure_frame(const std::string& output_file, double width, double height,
                         const FigureOptions& options);

/// `frame` grown by the room the drawn caption takes under it (with --caption, unless --size
/// gave both sides), so that the caption never squeezes the plots.
FigureFrame with_caption_room(FigureFrame frame, const std::string& output_file,
                              const std::string& caption, const FigureOptions& options);

/// "lc rgb '#...'" of series `index` (series_style without the marker).
std::string series_colour(std::size_t index);

/// `set terminal`, `set output` and the line and marker scale of `frame`, a script's first
/// lines. They define the gnuplot variable S, the marker scale: a script writes a marker's
/// size as `ps 1.5*S`, so that markers follow the figure's size.
std::string gnuplot_preamble(const FigureFrame& frame, const std::string& output_file);

/// " font ',N'": text `scale` times the frame's base size (titles are larger than tick labels).
std::string gnuplot_font(const FigureFrame& frame, double scale);

/// The characters of text `scale` times the base size that fit across `fraction` of the
/// frame's width: DejaVu Sans averages 0.6 em, with a margin.
std::size_t title_width(const FigureFrame& frame, double scale, double fraction = 1.0);

/// The caption of a figure: its title, then `facts` (fixed parameters, pairing), then the
/// conventions line unless --no-conventions. Written beside the figure as FILE.txt (for a
/// paper's caption) and, with --caption, drawn under it: `caption_lines` gives the gnuplot
/// commands that do (empty without --caption), `caption_margin` the screen fraction to keep
/// free at the bottom for them.
std::string figure_caption(const std::vector<std::string>& facts, const std::string& conventions,
                           const FigureOptions& options);
void write_caption_file(const std::string& output_file, const std::string& caption);
std::string caption_lines(const FigureFrame& frame, const std::string& caption,
                          const FigureOptions& options);
double caption_margin(const FigureFrame& frame, const std::string& caption,
                      const FigureOptions& options);

/// The top of a linear axis from 0 that shows `data_high` and keeps each of `references` well
/// inside it (at most 90% of the way up): a round number (1, 2, 2.5 or 5 times a power of 10).
double axis_top(double data_high, const std::vector<double>& references);

/// The step between tick labels that divides `span` into at most `most_steps` steps: a round
/// number (1, 2, 2.5 or 5 times a power of 10).
double tic_step(double span, int most_steps);

/// `set {axis}tics (...)` for a log axis over [low, high]: every decade labelled, and 2 and 5
/// times each when the range spans fewer than three decades, so that a log axis never shows
/// only two labels; minor tics between.
std::string log_tics(const std::string& axis, double low, double high);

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
/// characters is broken after its last ", " (or space) that fits.
std::string gnuplot_lines(const std::vector<std::string>& lines, std::size_t width);
/// A value for a gnuplot data file: 10 significant digits, or NaN (a missing value, which
/// gnuplot skips) for a non-finite one.
std::string gnuplot_number(double value);

}  // namespace bikeofc::cli
