// `bikeofc compare EXP:POINT EXP:POINT [--db FILE] [--format table|csv|json] [--confidence C]`:
// the difference between two sweep points (point_comparison.hpp) as a table, CSV or one JSON
// object; the output says whether the intervals are paired and, if not, why.

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "json_output.hpp"
#include "point_comparison.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

using nlohmann::ordered_json;

struct CompareOptions {
  std::string first, second;
  std::string db = "bikeofc.db";
  std::string format = "table";
  double confidence = 0.95;
};

void print(const ComparedPoint& a, const ComparedPoint& b, const PointComparison& c,
           const CompareOptions& options, std::ostream& out) {
  const double pa = double(c.skids_a) / double(c.trials_a),
               pb = double(c.skids_b) / double(c.trials_b);
  const std::string skid_method = c.skid_method();
  const std::string mean_method = c.mean_method();
  if (is_json_format(options.format)) {
    ordered_json row;
    row["a"] = {
        {"experiment", a.experiment.id}, {"point", a.point.index}, {"values", a.point.values}};
    row["b"] = {
        {"experiment", b.experiment.id}, {"point", b.point.index}, {"values", b.point.values}};
    row["paired"] = c.paired;
    if (!c.paired) row["unpaired_because"] = c.unpaired_because;
    row["confidence"] = options.confidence;
    row["trials_a"] = c.trials_a;
    row["trials_b"] = c.trials_b;
    row["skids_a"] = c.skids_a;
    row["skids_b"] = c.skids_b;
    row["skid_difference"] = json_number(pa - pb);
    row["skid_difference_low"] = json_number(c.skid_interval.low);
    row["skid_difference_high"] = json_number(c.skid_interval.high);
    row["skid_method"] = skid_method;
    if (c.paired) {
      row["discordant_a_only"] = c.counts.first_only;
      row["discordant_b_only"] = c.counts.second_only;
      row["mcnemar_exact_p"] = json_number(c.mcnemar_p);
    }
    for (const MeasureComparison& m : c.measures) {
      row[m.name + "_mean_a"] = json_number(m.mean_a);
      row[m.name + "_mean_b"] = json_number(m.mean_b);
      row[m.name + "_difference"] = json_number(m.difference.difference);
      row[m.name + "_difference_low"] = json_number(m.difference.interval.low);
      row[m.name + "_difference_high"] = json_number(m.difference.interval.high);
    }
    row["mean_method"] = mean_method;
    row["steady_count"] = c.steady;
    out << row.dump() << '\n';
    return;
  }
  Table table({{"quantity", Align::left},
               {"a"},
               {"b"},
               {"a - b"},
               {"low"},
               {"high"},
               {"method", Align::left},
               {"n"}});
  const bool csv = options.format == "csv";
  auto number = [&](double v, const char* format) {
    return csv ? exact_number(v) : format_number(v, format);
  };
  table.add_row({"skid", number(pa, "%.4f"), number(pb, "%.4f"), number(pa - pb, "%.4f"),
                 number(c.skid_interval.low, "%.4f"), number(c.skid_interval.high, "%.4f"),
                 skid_method,
                 std::to_string(c.paired ? c.counts.pairs() : std::min(c.trials_a, c.trials_b))});
  for (const MeasureComparison& m : c.measures) {
    table.add_row({m.name, number(m.mean_a, "%.5g"), number(m.mean_b, "%.5g"),
                   number(m.difference.difference, "%.4g"),
                   number(m.difference.interval.low, "%.4g"),
                   number(m.difference.interval.high, "%.4g"), mean_method,
                   std::to_string(m.difference.count)});
  }
  if (csv) {
    table.print_csv(out);
    return;
  }
  auto describe = [](const ComparedPoint& side) {
    return "experiment " + std::to_string(side.experiment.id) + " \"" + side.experiment.name +
           "\" point " + std::to_string(side.point.index) + " " + side.point.values.dump();
  };
  out << "a: " << describe(a) << "\nb: " << describe(b) << "\n";
  if (c.paired) {
    out << "common random numbers: " << c.counts.pairs() << " trials paired by index\n\n";
  } else {
    out << "independent samples (" << c.unpaired_because << "): unpaired intervals\n\n";
  }
  table.print_aligned(out);
  out << "\n"
      << format_number(100 * options.confidence, "%g")
      << "% intervals. skid: the probability over all trials; rms_cog_lean [rad] and max_curvature "
         "[1/m]: means over the trials without skid"
      << (c.paired ? " (pairs where neither skids)" : "") << ".\n";
  if (c.paired) {
    out << "McNemar exact p = " << format_number(c.mcnemar_p, "%.3g")
        << " (discordant pairs: " << c.counts.first_only << " only a skids, "
        << c.counts.second_only << " only b)\n";
  }
}

}  // namespace

void register_compare_command(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare",
      "Difference between two sweep points (skid probability, RMS lean, maximum curvature) with "
      "confidence intervals; paired when both use common random numbers (from the database)");
  command->add_option("a", options->first, "First point, EXPERIMENT:POINT")->required();
  command->add_option("b", options->second, "Second point, EXPERIMENT:POINT")->required();
  command->add_option("--db", options->db, "Result database (opened read-only)")
      ->capture_default_str();
  add_format_option(*command, options->format, {"table", "csv"}, "one object")
      ->capture_default_str();
  command->add_option("--confidence", options->confidence, "Confidence level of the intervals")
      ->check(CLI::Range(0.5, 0.9999))
      ->capture_default_str();
  command->callback([options] {
    storage::ResultStore store(options->db, storage::OpenMode::read_only);
    const ComparedPoint a = read_compared_point(store, options->first, options->db);
    const ComparedPoint b = read_compared_point(store, options->second, options->db);
    print(a, b, compare_points(a, b, options->confidence), *options, std::cout);
  });
}

}  // namespace bikeofc::cli
