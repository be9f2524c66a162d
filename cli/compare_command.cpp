// `bikeofc compare EXP:POINT EXP:POINT [--db FILE] [--format table|csv|json] [--confidence C]`:
// the difference between two sweep points in skid probability and in the mean RMS lean and
// maximum curvature, with confidence intervals. When both points' trials are driven by common
// random numbers (the same seed, dt and duration, and "random_numbers": "common"), trial k of
// one pairs with trial k of the other and the intervals are the paired ones (Newcombe's hybrid
// score interval, McNemar's exact test, the paired t interval); otherwise the points are
// independent samples (Newcombe's unpaired interval, Welch's t), and the output says which.

#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <variant>

#include "bikeofc/analysis/comparison.hpp"
#include "bikeofc/analysis/distributions.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "commands.hpp"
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

// One side of the comparison: a point of a trials experiment and its stored trials.
struct Side {
  std::string label;  // "EXP:POINT"
  storage::ExperimentRow experiment;
  spec::SweepPoint point;
  std::map<std::int64_t, core::TrialResult> trials;  // by trial index
};

Side read_side(storage::ResultStore& store, const std::string& text, const std::string& db) {
  const std::size_t colon = text.find(':');
  std::int64_t experiment_id = 0, point = 0;
  try {
    std::size_t used = 0;
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    experiment_id = std::stoll(text.substr(0, colon), &used);
    if (used != colon) throw std::invalid_argument("trailing text");
    point = std::stoll(text.substr(colon + 1), &used);
    if (used != text.size() - colon - 1) throw std::invalid_argument("trailing text");
  } catch (const std::logic_error&) {
    throw UsageError(text + ": a point is EXPERIMENT:POINT, e.g. 3:12");
  }
  Side side;
  side.label = text;
  const auto experiment = store.experiment(experiment_id);
  if (!experiment)
    throw UsageError(text + ": no experiment " + std::to_string(experiment_id) + " in '" + db +
                     "'");
  side.experiment = *experiment;
  const spec::ExperimentSpec spec =
      spec::parse_experiment(nlohmann::json::parse(experiment->spec_json));
  if (!std::holds_alternative<spec::TrialsComputation>(spec.computation))
    throw UsageError(text + ": experiment " + std::to_string(experiment_id) +
                     " is a stability experiment; compare compares trials");
  if (point < 0 || point >= spec.point_count())
    throw UsageError(text + ": experiment " + std::to_string(experiment_id) + " has points 0 to " +
                     std::to_string(spec.point_count() - 1));
  side.point = spec.point(point);
  for (const storage::StoredTrial& trial : store.trials(experiment_id, point))
    side.trials.emplace(trial.trial, trial.result);
  if (side.trials.size() < 2)
    throw UsageError(text + ": has " + std::to_string(side.trials.size()) +
                     " stored trials; a comparison needs at least 2");
  return side;
}

// Why two points are not paired, or nullopt when they are.
std::optional<std::string> unpaired_reason(const Side& a, const Side& b) {
  const core::TrialSettings& ta = a.point.point.trial;
  const core::TrialSettings& tb = b.point.point.trial;
  if (ta.random_numbers != core::RandomNumbers::common ||
      tb.random_numbers != core::RandomNumbers::common)
    return std::string("not both \"random_numbers\": \"common\"");
  if (a.experiment.seed != b.experiment.seed) return std::string("their seeds differ");
  if (ta.dt != tb.dt || ta.duration != tb.duration)
    return std::string("their dt or duration differ");
  return std::nullopt;
}

struct MeasureComparison {
  std::string name;
  double mean_a, mean_b;
  analysis::MeanDifference difference;
};

struct Comparison {
  bool paired = false;
  std::string unpaired_because;
  std::int64_t trials_a = 0, trials_b = 0, skids_a = 0, skids_b = 0;
  analysis::PairedCounts counts;  // paired only
  analysis::Interval skid_interval{0, 0};
  double mcnemar_p = std::nan("");
  std::vector<MeasureComparison> measures;
  std::int64_t steady = 0;  // pairs (or the smaller sample) without skid
};

double mean_of(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return values.empty() ? std::nan("") : sum / static_cast<double>(values.size());
}

Comparison compare(const Side& a, const Side& b, double confidence) {
  Comparison out;
  const double z = analysis::normal_quantile(0.5 + confidence / 2.0);
  const auto why = unpaired_reason(a, b);
  out.paired = !why.has_value();
  out.unpaired_because = why.value_or("");
  // The measures over the trials without skid (as the point summaries give them).
  const std::vector<std::pair<std::string, double core::TrialResult::*>> fields = {
      {"rms_cog_lean", &core::TrialResult::rms_cog_lean},
      {"max_curvature", &core::TrialResult::max_curvature}};
  std::vector<std::vector<double>> values_a(fields.size()), values_b(fields.size());
  if (out.paired) {
    for (const auto& [trial, result_a] : a.trials) {
      const auto it = b.trials.find(trial);
      if (it == b.trials.end()) continue;
      const core::TrialResult& result_b = it->second;
      (result_a.skid ? (result_b.skid ? out.counts.both : out.counts.first_only)
                     : (result_b.skid ? out.counts.second_only : out.counts.neither))++;
      if (result_a.skid || result_b.skid) continue;
      for (std::size_t f = 0; f < fields.size(); ++f) {
        values_a[f].push_back(result_a.*fields[f].second);
        values_b[f].push_back(result_b.*fields[f].second);
      }
    }
    out.trials_a = out.trials_b = out.counts.pairs();
    out.skids_a = out.counts.both + out.counts.first_only;
    out.skids_b = out.counts.both + out.counts.second_only;
    if (out.counts.pairs() == 0) throw UsageError("the two points have no trial index in common");
    out.skid_interval = analysis::newcombe_paired_difference(out.counts, z);
    out.mcnemar_p = analysis::mcnemar_exact_p(out.counts.first_only, out.counts.second_only);
  } else {
    auto collect = [&](const Side& side, std::int64_t& trials, std::int64_t& skids,
                       std::vector<std::vector<double>>& values) {
      for (const auto& [trial, result] : side.trials) {
        ++trials;
        if (result.skid) {
          ++skids;
          continue;
        }
        for (std::size_t f = 0; f < fields.size(); ++f)
          values[f].push_back(result.*fields[f].second);
      }
    };
    collect(a, out.trials_a, out.skids_a, values_a);
    collect(b, out.trials_b, out.skids_b, values_b);
    out.skid_interval = analysis::newcombe_unpaired_difference(out.skids_a, out.trials_a,
                                                               out.skids_b, out.trials_b, z);
  }
  out.steady = static_cast<std::int64_t>(std::min(values_a[0].size(), values_b[0].size()));
  for (std::size_t f = 0; f < fields.size(); ++f) {
    if (values_a[f].size() < 2 || values_b[f].size() < 2) continue;
    out.measures.push_back(
        {fields[f].first, mean_of(values_a[f]), mean_of(values_b[f]),
         out.paired ? analysis::paired_mean_difference(values_a[f], values_b[f], confidence)
                    : analysis::welch_mean_difference(values_a[f], values_b[f], confidence)});
  }
  return out;
}

void print(const Side& a, const Side& b, const Comparison& c, const CompareOptions& options,
           std::ostream& out) {
  const double pa = double(c.skids_a) / double(c.trials_a),
               pb = double(c.skids_b) / double(c.trials_b);
  const std::string skid_method =
      c.paired ? "Newcombe paired hybrid score" : "Newcombe unpaired hybrid score";
  const std::string mean_method = c.paired ? "paired t" : "Welch t";
  if (options.format == "json") {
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
  auto describe = [](const Side& side) {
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
  command->add_option("--format", options->format, "table, csv, or json (one object)")
      ->check(CLI::IsMember({"table", "csv", "json"}))
      ->capture_default_str();
  command->add_option("--confidence", options->confidence, "Confidence level of the intervals")
      ->check(CLI::Range(0.5, 0.9999))
      ->capture_default_str();
  command->callback([options] {
    storage::ResultStore store(options->db, storage::OpenMode::read_only);
    const Side a = read_side(store, options->first, options->db);
    const Side b = read_side(store, options->second, options->db);
    print(a, b, compare(a, b, options->confidence), *options, std::cout);
  });
}

}  // namespace bikeofc::cli
