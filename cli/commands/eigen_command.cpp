// `bikeofc eigen`: the uncontrolled plant's eigenvalues against forward speed, in the style
// of Meijaard et al. (2007) Fig. 3, with the speeds at which its stability changes.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bikeofc/core/plant_eigenvalues.hpp"
#include "commands.hpp"
#include "gnuplot.hpp"
#include "json_output.hpp"

namespace bikeofc::cli {
namespace {

struct EigenOptions {
  core::ModelSpec model;
  std::string bicycle = "bdp";
  bool no_upper_body = false;
  std::string speeds = "linspace:0:10:101";
  std::string format = "table";
  std::string plot;
  FigureOptions figure;  // of --plot
};

// An enum option: its choices spelled as core::to_string spells them (as specs and results
// do), checked by name so that the help and the errors list the names.
template <class Enum>
void add_choice(CLI::App& command, const std::string& name, Enum& target,
                std::initializer_list<Enum> values, const std::string& help) {
  auto names = std::make_shared<std::map<std::string, Enum>>();
  std::vector<std::string> spelled;
  for (Enum value : values) {
    names->emplace(core::to_string(value), value);
    spelled.emplace_back(core::to_string(value));
  }
  command
      .add_option_function<std::string>(
          name, [names, &target](const std::string& text) { target = names->at(text); }, help)
      ->check(CLI::IsMember(spelled))
      ->default_str(core::to_string(target));
}

/// "linspace:FIRST:LAST:COUNT" or a comma-separated list, ascending, each in [0, 20].
std::vector<double> parse_speeds(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return UsageError("--speeds " + text + ": " + why);
  };
  std::vector<double> speeds;
  if (text.rfind("linspace:", 0) == 0) {
    double first = 0, last = 0;
    int count = 0;
    char tail = 0;
    if (std::sscanf(text.c_str() + 9, "%lf:%lf:%d%c", &first, &last, &count, &tail) != 3) {
      throw bad("expected linspace:FIRST:LAST:COUNT");
    }
    if (count < 2 || count > 100000) throw bad("COUNT must be in [2, 100000]");
    for (int i = 0; i < count; ++i) speeds.push_back(first + (last - first) * i / (count - 1));
  } else {
    std::istringstream in(text);
    for (std::string item; std::getline(in, item, ',');) {
      std::size_t used = 0;
      try {
        speeds.push_back(std::stod(item, &used));
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != item.size() || item.empty()) throw bad("'" + item + "' is not a number");
    }
  }
  if (speeds.empty()) throw bad("no speeds");
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    if (!(speeds[i] >= 0 && speeds[i] <= 20)) throw bad("every speed must be in [0, 20] m/s");
    if (i > 0 && !(speeds[i] > speeds[i - 1])) throw bad("speeds must ascend");
  }
  return speeds;
}

std::string change_name(const core::StabilityChange& change) {
  if (change.oscillatory && change.stabilising) return "weave";
  if (!change.oscillatory && !change.stabilising) return "capsize";
  return std::string(change.oscillatory ? "oscillatory" : "real") +
         (change.stabilising ? " stabilising" : " destabilising");
}

std::string format_speed(double speed) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m/s", speed);
  return text;
}

std::string change_text(const core::StabilityChange& change) {
  std::ostringstream out;
  out.precision(10);
  out << change_name(change) << " speed " << change.speed
      << " m/s: " << (change.oscillatory ? "a complex pair" : "a real eigenvalue")
      << " crosses to the "
      << (change.stabilising ? "left (stable above)" : "right (unstable above)");
  return out.str();
}

std::string describe(const EigenOptions& options) {
  std::ostringstream out;
  if (options.model.kind == core::ModelKind::sdp) {
    out << "SDP with its passive joints";
  } else {
    out << (options.no_upper_body ? "bicycle alone" : "BDP with its upper body and passive joints")
        << " (" << options.bicycle << " bicycle)";
  }
  if (!(options.model.kind == core::ModelKind::bdp && options.no_upper_body)) {
    out << ", damping " << core::to_string(options.model.joints.damping) << " (zeta "
        << options.model.joints.damping_ratio << ", tau " << options.model.joints.time_constant
        << " s), hip torque " << core::to_string(options.model.hip_torque);
  }
  out << ", g = " << options.model.gravity;
  return out.str();
}

void write_plot(const EigenOptions& options, const std::vector<double>& speeds,
                const std::vector<core::Spectrum>& spectra,
                const std::vector<core::StabilityChange>& changes) {
  const std::string out = options.plot;
  FigureFrame frame = figure_frame(out, 10.0, 7.5, options.figure);
  const std::string caption = figure_caption(
      {"eigenvalues of the uncontrolled plant against forward speed", describe(options)}, "",
      options.figure);
  write_caption_file(out, caption);
  frame = with_caption_room(frame, out, caption, options.figure);
  const std::string data_file = out + ".dat", script_file = out + ".gp";
  const std::size_t modes = spectra.front().size();
  {
    std::ofstream data(data_file);
    data.precision(17);
    for (std::size_t i = 0; i < speeds.size(); ++i) {
      data << speeds[i];
      for (const auto& value : spectra[i])
        data << ' ' << value.real() << ' ' << std::abs(value.imag());
      data << '\n';
    }
  }
  {
    std::ofstream script(script_file);
    const double bottom = caption_margin(frame, caption, options.figure);
    script << gnuplot_preamble(frame, out) << caption_lines(frame, caption, options.figure)
           << "set size 1," << 1.0 - bottom << "\nset origin 0," << bottom << "\n"
           << "set title 'Eigenvalues against speed'" << gnuplot_font(frame, 1.1)
           << "\nset xlabel 'forward speed v [m/s]'\nset ylabel 'eigenvalue [1/s]'\nset grid\n"
           << "set key outside right top\nset xzeroaxis lt -1\n";
    // Each change's name at its own height (a stair down), so that names of nearby changes
    // never cover each other.
    double label_height = 0.96;
    for (const auto& change : changes) {
      script << "set arrow from " << change.speed << ", graph 0 to " << change.speed
             << ", graph 1 nohead dt 3 lc 'gray40'\n"
             << "set label "
             << gnuplot_quote(change_name(change) + " " + format_speed(change.speed)) << " at "
             << change.speed << ", graph " << label_height << " left offset 0.5,0"
             << gnuplot_font(frame, 0.9) << "\n";
      label_height = label_height > 0.7 ? label_height - 0.07 : 0.96;
    }
    script << "plot ";
    for (std::size_t k = 0; k < modes; ++k) {
      script << (k ? ", " : "") << gnuplot_quote(data_file) << " using 1:" << 2 + 2 * k
             << " with points pt 7 ps 0.5*S lc 'black' " << (k ? "notitle" : "title 'real part'")
             << ", " << gnuplot_quote(data_file) << " using 1:" << 3 + 2 * k
             << " with points pt 6 ps 0.5*S lc 'gray50' "
             << (k ? "notitle" : "title '|imaginary part|'");
    }
    script << "\n";
  }
  run_gnuplot(script_file, {data_file}, options.figure);
  std::cerr << "plot: " << out << "\n";
}

void run(EigenOptions options) {
  if (options.no_upper_body && options.model.kind != core::ModelKind::bdp) {
    throw UsageError("--no-upper-body: only for --model bdp (the SDP has no separate bicycle)");
  }
  if (options.bicycle == "meijaard2007")
    options.model.bdp.bicycle = core::BenchmarkDesignParameters::meijaard2007();
  const std::vector<double> speeds = parse_speeds(options.speeds);
  const auto spectrum = [&](double speed) {
    return options.no_upper_body ? core::bicycle_spectrum(options.model, speed)
                                 : core::plant_spectrum(options.model, speed);
  };
  std::vector<core::Spectrum> spectra;
  for (double speed : speeds) spectra.push_back(spectrum(speed));
  const auto changes = core::stability_changes(spectrum, speeds);

  if (is_json_format(options.format)) {
    nlohmann::json out{{"plant", describe(options)},
                       {"speeds", nlohmann::json::array()},
                       {"changes", nlohmann::json::array()}};
    for (std::size_t i = 0; i < speeds.size(); ++i) {
      nlohmann::json values = nlohmann::json::array();
      for (const auto& value : spectra[i]) values.push_back({value.real(), value.imag()});
      out["speeds"].push_back({{"speed", speeds[i]}, {"eigenvalues", values}});
    }
    for (const auto& change : changes) {
      out["changes"].push_back({{"name", change_name(change)},
                                {"speed", change.speed},
                                {"stabilising", change.stabilising},
                                {"oscillatory", change.oscillatory}});
    }
    std::cout << out.dump() << "\n";
  } else {
    const bool csv = options.format == "csv";
    const std::size_t modes = spectra.front().size();
    std::cout.precision(csv ? 17 : 6);
    if (!csv) std::cout << "# " << describe(options) << "\n";
    std::cout << "speed";
    for (std::size_t k = 1; k <= modes; ++k)
      std::cout << (csv ? "," : "\t") << "re" << k << (csv ? "," : "\t") << "im" << k;
    std::cout << "\n";
    for (std::size_t i = 0; i < speeds.size(); ++i) {
      std::cout << speeds[i];
      for (const auto& value : spectra[i])
        std::cout << (csv ? "," : "\t") << value.real() << (csv ? "," : "\t") << value.imag();
      std::cout << "\n";
    }
    if (!csv) {
      if (changes.empty())
        std::cout << "# no change of stability between " << speeds.front() << " and "
                  << speeds.back() << " m/s\n";
      for (const auto& change : changes) std::cout << "# " << change_text(change) << "\n";
    }
  }
  if (!options.plot.empty()) write_plot(options, speeds, spectra, changes);
}

}  // namespace

void register_eigen_command(CLI::App& app) {
  auto* command = app.add_subcommand("eigen",
                                     "Eigenvalues of the uncontrolled plant against forward speed, "
                                     "with its weave and capsize speeds");
  auto options = std::make_shared<EigenOptions>();
  core::ModelSpec& model = options->model;
  add_choice(*command, "--model", model.kind, {core::ModelKind::sdp, core::ModelKind::bdp},
             "Plant");
  command
      ->add_option("--bicycle", options->bicycle,
                   "The BDP's bicycle: bdp ([M]'s, the default of every BDP experiment) or "
                   "meijaard2007 ([MP] Table 1)")
      ->check(CLI::IsMember({"bdp", "meijaard2007"}))
      ->capture_default_str();
  command->add_flag(
      "--no-upper-body", options->no_upper_body,
      "BDP: the bicycle alone (the benchmark equations, no upper body, no joint stiffness)");
  command
      ->add_option("--speeds", options->speeds,
                   "linspace:FIRST:LAST:COUNT or a list v1,v2,... [m/s], ascending, in [0, 20]")
      ->capture_default_str();
  command->add_option("--gravity", model.gravity, "g [m/s^2], in (0, 100]")
      ->check(CLI::Range(1e-9, 100.0))
      ->capture_default_str();
  add_choice(*command, "--damping", model.joints.damping,
             {core::DampingConvention::literal, core::DampingConvention::critical},
             "Joint damping convention (MODEL.md section 6 item 1)");
  command
      ->add_option("--damping-ratio", model.joints.damping_ratio,
                   "Joint damping ratio zeta, in [0, 10]")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  command
      ->add_option("--time-constant", model.joints.time_constant,
                   "Joint time constant tau [s], in (0, 10]")
      ->check(CLI::Range(1e-9, 10.0))
      ->capture_default_str();
  add_choice(*command, "--hip-torque", model.hip_torque,
             {core::HipTorqueForm::internal, core::HipTorqueForm::upper_body},
             "Hip torque form (MODEL.md section 1)");
  add_format_option(*command, options->format, {"table", "csv"}, "one object")
      ->capture_default_str();
  command->add_option("--plot", options->plot,
                      "Also draw the eigenvalues against speed into this .png, .pdf or .svg file");
  add_figure_options(*command, options->figure);
  command->callback([options] { run(*options); });
}

}  // namespace bikeofc::cli
