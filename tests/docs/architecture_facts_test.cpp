// docs/ARCHITECTURE.md's facts that the code decides, read from the code (issue 30 found 6
// of 10 stale: 48 registry entries where there were 90, schema 8 where it was 10, a kind
// "refused by the coordinator" that ran): the parameter registry's size and its sweepable
// share, the schema version, the compatible version and the migration steps, every
// experiment kind, model, controller and integrator, the protocol version, the summary block,
// the tables and views of the schema, the subcommands, the public headers of core and spec,
// and the test directories. The target list is build_targets_test.cpp's, the paths
// doc_paths_test.cpp's.

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/core/trial_summary.hpp"
#include "bikeofc/spec/computation.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "doc_text.hpp"

namespace {

using bikeofc::docs::matches_in;
using bikeofc::docs::names_in_backticks;
using bikeofc::docs::section;
using bikeofc::docs::source_text;

const std::string& architecture() {
  static const std::string text = source_text("docs/ARCHITECTURE.md");
  return text;
}

/// The integer that `pattern`'s first group matches in ARCHITECTURE.md (whitespace in the
/// text may be a line break), or -1 when the sentence is missing.
long long stated(const std::string& pattern) {
  std::smatch match;
  if (!std::regex_search(architecture(), match, std::regex(pattern))) return -1;
  return std::stoll(match[1]);
}

TEST(ArchitectureFacts, TheRegistrySizeIsTheRegistrys) {
  long long sweepable = 0;
  for (const auto& parameter : bikeofc::core::parameters()) sweepable += parameter.sweepable;
  const auto total = static_cast<long long>(bikeofc::core::parameters().size());
  EXPECT_EQ(stated(R"(\((\d+)\s+entries:)"), total);
  EXPECT_EQ(stated(R"(entries:\s+(\d+)\s+top-level)"), total - sweepable);
  EXPECT_EQ(stated(R"((\d+)\s+sweepable\s+point\s+parameters)"), sweepable);
}

TEST(ArchitectureFacts, TheSchemaVersionsAreTheStores) {
  EXPECT_EQ(stated(R"(`kResultSchemaVersion`\s+=\s+(\d+))"),
            bikeofc::storage::kResultSchemaVersion);
  // The compatible version is stamped by the schema script.
  const std::string schema = source_text("schemas/results.sql");
  std::smatch match;
  ASSERT_TRUE(
      std::regex_search(schema, match, std::regex(R"(VALUES \('compatible_version', (\d+)\))")));
  EXPECT_EQ(stated(R"(`schema_meta.compatible_version`\s+\((\d+))"), std::stoll(match[1]));
}

TEST(ArchitectureFacts, EveryKindIsDescribedAndNoneIsSaidToBeRefused) {
  for (const std::string_view kind : bikeofc::spec::kind_names()) {
    std::string type(kind);
    type[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(type[0])));
    EXPECT_NE(architecture().find("`" + type + "Computation`"), std::string::npos)
        << "ARCHITECTURE.md does not describe the kind " << kind;
  }
  EXPECT_EQ(architecture().find("refused by the coordinator"), std::string::npos);
}

/// The number that `pattern`'s first group matches in `text` (digit group commas and
/// apostrophes dropped, as in 100,000 and 100'000), or NaN when it does not match.
double number_in(const std::string& text, const std::string& pattern) {
  std::smatch match;
  if (!std::regex_search(text, match, std::regex(pattern))) return std::nan("");
  std::string digits = match[1];
  std::erase_if(digits, [](char c) { return c == ',' || c == '\''; });
  return std::stod(digits);
}

// The numbers ARCHITECTURE.md states that are constants and defaults of the code (most of them
// the Runner section's), read
// where the code spells them: a change of either side fails here, and so does a rewording
// that the patterns no longer find.
TEST(ArchitectureFacts, ItsNumbersAreTheCodes) {
  struct Fact {
    const char* file;
    const char* code;     // its first group is the code's value
    const char* doc;      // its first group is ARCHITECTURE.md's
    double doc_unit = 1;  // the code's value of one of the doc's units (1000: ms for s)
  };
  const Fact facts[] = {
      {"kinds/trials/coordinator/trials_jobs.cpp", R"(target_job_seconds = ([\d.]+);)",
       R"(about\s+([\d.]+)\s+s\s+of\s+estimated)"},
      {"kinds/trials/coordinator/trials_jobs.cpp", R"(min_jobs_per_experiment = (\d+);)",
       R"(at\s+most\s+1/(\d+)\s+of\s+the\s+experiment's)"},
      {"protocol/include/bikeofc/protocol/messages.hpp", R"(max_job_trials = ([\d']+);)",
       R"(min\(trials\s+per\s+point,\s+([\d,]+)\))"},
      {"coordinator/include/bikeofc/coordinator/job_scheduler.hpp",
       R"(double safety_factor = ([\d.]+);)", R"(clamp\(([\d.]+)\s+×)"},
      {"coordinator/include/bikeofc/coordinator/job_scheduler.hpp",
       R"(double floor_seconds = ([\d.]+);)", R"(remaining\s+results,\s+([\d.]+)\s+s,)"},
      {"coordinator/include/bikeofc/coordinator/job_scheduler.hpp",
       R"(double cap_seconds = ([\d.]+);)", R"(results,\s+[\d.]+\s+s,\s+([\d.]+)\s+s\))"},
      {"coordinator/include/bikeofc/coordinator/job_scheduler.hpp",
       R"(int quarantine_after = (\d+);)", R"(misses\s+(\d+)\s+deadlines\s+in\s+a\s+row)"},
      {"coordinator/include/bikeofc/coordinator/job_scheduler.hpp", R"(int max_attempts = (\d+);)",
       R"(retried\s+up\s+to\s+(\d+)\s+attempts)"},
      {"coordinator/include/bikeofc/coordinator/coordinator_service.hpp",
       R"(double flush_seconds = ([\d.]+);)", R"(at\s+least\s+every\s+([\d.]+)\s+s\s+or)"},
      {"coordinator/include/bikeofc/coordinator/coordinator_service.hpp",
       R"(std::size_t flush_rows = (\d+);)", R"(or\s+every\s+([\d,]+)\s+rows)"},
      {"storage/include/bikeofc/storage/result_store.hpp", R"(kPointsPerTransaction = (\d+);)",
       R"(transactions\s+of\s+([\d,]+)\s+points)"},
      {"worker/include/bikeofc/worker/prepared_point_cache.hpp", R"(capacity = (\d+)\))",
       R"(the\s+last\s+(\d+)\s+points\s+prepared)"},
      {"cmake/CoreSourceHash.cmake", R"(SUBSTRING "\$\{hash\}" 0 (\d+))",
       R"(the\s+first\s+(\d+)\s+hex\s+digits)"},
      {"worker/src/worker_service.cpp",
       R"(heartbeat_interval = std::chrono::milliseconds\((\d+)\))",
       R"(re-announce\s+every\s+(\d+)\s+s)", 1000},
  };
  for (const auto& fact : facts) {
    const double code = number_in(source_text(fact.file), fact.code);
    const double doc = number_in(architecture(), fact.doc);
    EXPECT_FALSE(std::isnan(code)) << fact.file << " no longer spells " << fact.code;
    EXPECT_FALSE(std::isnan(doc)) << "ARCHITECTURE.md no longer says " << fact.doc;
    EXPECT_EQ(doc * fact.doc_unit, code) << fact.file << ": " << fact.code;
  }
}

TEST(ArchitectureFacts, EveryMigrationStepIsDescribed) {
  const auto oldest = std::stoll(matches_in(source_text("storage/src/schema_migration.hpp"),
                                            R"(kOldestMigratedSchemaVersion = (\d+);)")
                                     .at(0));
  const long long current = bikeofc::storage::kResultSchemaVersion;
  EXPECT_EQ(stated(R"(a\s+file\s+of\s+version\s+(\d+)\s+to)"), oldest);
  EXPECT_EQ(stated(R"(a\s+file\s+of\s+version\s+\d+\s+to\s+(\d+)\s+is\s+migrated)"), current - 1);
  for (auto version = oldest; version < current; ++version) {
    const auto step = std::to_string(version) + "\u2192" + std::to_string(version + 1);
    EXPECT_NE(architecture().find(step), std::string::npos)
        << "ARCHITECTURE.md does not describe the migration step " << step;
  }
}

// As specs spell them: the registry's choices of "model", "controller" and "integrator" are
// the enums' names.
TEST(ArchitectureFacts, EveryModelControllerAndIntegratorIsNamed) {
  for (const char* parameter : {"model", "controller", "integrator"}) {
    const auto* found = bikeofc::core::find_parameter(parameter);
    ASSERT_NE(found, nullptr) << parameter;
    ASSERT_FALSE(found->choices.empty()) << parameter;
    for (const auto choice : found->choices) {
      EXPECT_TRUE(names_in_backticks(architecture(), std::string(choice)))
          << "ARCHITECTURE.md does not name the " << parameter << " `" << choice << "`";
    }
  }
}

TEST(ArchitectureFacts, TheProtocolVersionIsTheIdls) {
  const auto idl =
      matches_in(source_text("schemas/bikeofc.idl"), R"(const long PROTOCOL_VERSION = (\d+);)");
  ASSERT_EQ(idl.size(), 1U);
  EXPECT_EQ(stated(R"(`PROTOCOL_VERSION`\s+(\d+))"), std::stoll(idl[0]));
}

TEST(ArchitectureFacts, TheSummaryBlockIsTheCores) {
  EXPECT_EQ(stated(R"(`core::kSummaryBlockTrials`\s+\((\d+)\))"),
            bikeofc::core::kSummaryBlockTrials);
}

// In the paragraph that lists them, "Tables (`schemas/results.sql`): ...".
TEST(ArchitectureFacts, EveryTableAndViewIsDescribed) {
  const auto storage = section(architecture(), "## Storage");
  const auto begin = storage.find("Tables (`schemas/results.sql`)");
  ASSERT_NE(begin, std::string::npos);
  const auto tables = storage.substr(begin, storage.find("\n\n", begin) - begin);
  const auto names =
      matches_in(source_text("schemas/results.sql"),
                 R"(CREATE\s+(?:TEMP\s+)?(?:TABLE|VIEW)\s+(?:IF\s+NOT\s+EXISTS\s+)?(\w+))");
  ASSERT_GE(names.size(), 8U);
  for (const auto& name : names) {
    EXPECT_TRUE(names_in_backticks(tables, name))
        << "ARCHITECTURE.md's list of tables and views leaves out " << name;
  }
}

TEST(ArchitectureFacts, EverySubcommandIsDescribed) {
  const auto command_line = section(architecture(), "## Command line");
  std::size_t subcommands = 0;
  for (const auto& file : bikeofc::docs::source_tree().files) {
    if (!file.starts_with("cli/") || !file.ends_with(".cpp")) continue;
    for (const auto& name : matches_in(source_text(file), R"re(add_subcommand\(\s*"([\w-]+)")re")) {
      ++subcommands;
      EXPECT_TRUE(names_in_backticks(command_line, name))
          << "ARCHITECTURE.md's Command line does not describe `bikeofc " << name << "` (" << file
          << ")";
    }
  }
  EXPECT_GE(subcommands, 10U);
}

TEST(ArchitectureFacts, TheExitCodesAreTheTables) {
  std::set<long long> code;
  for (const auto& value :
       matches_in(source_text("cli/commands/exit_codes.hpp"), R"(\n\s+\w+ = (\d+),)")) {
    code.insert(std::stoll(value));
  }
  const auto listed = matches_in(architecture(), R"(and\s+the\s+man\s+page:\s+([^;]+);)");
  ASSERT_EQ(listed.size(), 1U) << "ARCHITECTURE.md no longer lists the exit codes";
  std::set<long long> doc;
  for (const auto& value : matches_in(listed[0], R"((\d+))")) doc.insert(std::stoll(value));
  EXPECT_GE(code.size(), 3U);
  EXPECT_EQ(doc, code);
}

// The headers the core and spec rows of Parts enumerate, by their names without .hpp.
TEST(ArchitectureFacts, EveryPublicHeaderOfCoreAndSpecIsNamed) {
  const auto parts = section(architecture(), "## Parts");
  for (const std::string part : {"core", "spec"}) {
    const auto row = parts.substr(parts.find("| `" + part + "/` |"));
    const auto row_text = row.substr(0, row.find('\n'));
    const auto directory = part + "/include/bikeofc/" + part + "/";
    for (const auto& file : bikeofc::docs::source_tree().files) {
      if (!file.starts_with(directory) || !file.ends_with(".hpp")) continue;
      const auto name = file.substr(directory.size(), file.size() - directory.size() - 4);
      EXPECT_TRUE(names_in_backticks(row_text, name) || names_in_backticks(row_text, name + ".hpp"))
          << "ARCHITECTURE.md's row of " << part << "/ does not name its public header " << file;
    }
  }
}

TEST(ArchitectureFacts, EveryTestDirectoryIsInTheTable) {
  const auto tests = section(architecture(), "## Tests");
  const auto parts = matches_in(source_text("tests/CMakeLists.txt"), R"(foreach\(part ([\w ]+)\))");
  ASSERT_EQ(parts.size(), 1U);
  std::size_t directories = 0;
  for (const auto& part : matches_in(parts[0], R"((\w+))")) {
    ++directories;
    EXPECT_TRUE(names_in_backticks(tests, "tests/" + part))
        << "ARCHITECTURE.md's Tests does not describe tests/" << part;
  }
  EXPECT_GE(directories, 5U);
}

// The labels column of the Tests table against the LABELS of each directory's CMakeLists.txt
// (the words after LABELS, up to the next keyword: `LABELS runner integrity TIMEOUT 400`,
// `LABELS "cli;runner"`), directory by directory, both ways.
TEST(ArchitectureFacts, EveryTestLabelIsInTheTable) {
  const auto tests = section(architecture(), "## Tests");
  std::map<std::string, std::set<std::string>> listed;
  std::string directory;
  for (const auto& row : matches_in(tests, R"(\n(\|[^\n]*\|))")) {
    const auto cells = matches_in(row, R"(\|([^|]*))");
    if (cells.size() < 3) continue;
    const auto named = matches_in(cells[0], R"(`(tests/\w+)`)");
    if (!named.empty()) directory = named[0];
    if (directory.empty()) continue;
    for (const auto& label : matches_in(cells[cells.size() - 2], R"(([a-z]+))")) {
      listed[directory].insert(label);
    }
  }
  ASSERT_GE(listed.size(), 5U) << "no Tests table with labels in ARCHITECTURE.md";
  for (const auto& [listed_directory, labels] : listed) {
    std::set<std::string> used;
    std::string cmake = source_text(listed_directory + "/CMakeLists.txt");
    // Comments say "LABELS" too.
    cmake = std::regex_replace(cmake, std::regex(R"(#[^\n]*)"), "");
    for (const auto& words : matches_in(cmake, R"(LABELS\s+"?([a-z;]+(?:\s+[a-z]+)*))")) {
      for (const auto& label : matches_in(words, R"(([a-z]+))")) used.insert(label);
    }
    EXPECT_EQ(labels, used) << "the labels of " << listed_directory;
  }
}

}  // namespace
