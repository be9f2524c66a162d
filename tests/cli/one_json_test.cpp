// One JSON (issue 33 item 3): `--format json` is one document on every command, whatever the
// number of rows (json.load / pandas.read_json read it), `--format jsonl` one object per line
// (read_json(lines=True)), and `--json` the same as `--format json`.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_process.hpp"
#include "stored_experiment.hpp"

namespace {

std::size_t line_count(const std::string& text) {
  std::istringstream lines(text);
  std::size_t count = 0;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_TRUE(nlohmann::json::parse(line).is_object()) << line;  // each line one object
    ++count;
  }
  return count;
}

TEST(OneJson, JsonIsOneDocumentAndJsonlOneObjectPerLineOnEveryListingCommand) {
  const StoredExperiment stored;
  const std::string db = " --db " + stored.database();
  const std::string id = std::to_string(stored.id());
  // Each with more than one row: JSON Lines would fail to parse as one document.
  for (const std::string& command : std::vector<std::string>{
           "experiments", "status", "results " + id, "results " + id + " --trials", "results 2"}) {
    const Output json = run_bikeofc(command + db + " --format json");
    ASSERT_EQ(json.exit_code, 0) << command << ": " << json.text;
    const nlohmann::json document = nlohmann::json::parse(json.text);
    ASSERT_TRUE(document.is_array()) << command << ": " << json.text;
    ASSERT_GE(document.size(), 2u) << command;
    const Output alias = run_bikeofc(command + db + " --json");
    EXPECT_EQ(alias.text, json.text) << command;
    const Output lines = run_bikeofc(command + db + " --format jsonl");
    ASSERT_EQ(lines.exit_code, 0) << command << ": " << lines.text;
    EXPECT_EQ(line_count(lines.text), document.size()) << command << ": " << lines.text;
    EXPECT_EQ(nlohmann::json::parse(lines.text.substr(0, lines.text.find('\n'))), document[0]);
  }
}

TEST(OneJson, PointCommandsTakeFormatAndKeepTheirJsonFlag) {
  for (const std::string& command :
       std::vector<std::string>{"model --model sdp", "stability --model sdp", "trial"}) {
    const Output flag = run_bikeofc(command + " --json");
    const Output format = run_bikeofc(command + " --format json");
    ASSERT_EQ(flag.exit_code, 0) << command << ": " << flag.text;
    EXPECT_EQ(flag.text, format.text) << command;
    EXPECT_NO_THROW(nlohmann::json::parse(flag.text)) << command << ": " << flag.text;
  }
  const Output trials = run_bikeofc("trial --trials 3 --format json");
  ASSERT_EQ(trials.exit_code, 0) << trials.text;
  EXPECT_EQ(nlohmann::json::parse(trials.text).size(), 3u);
  EXPECT_EQ(line_count(run_bikeofc("trial --trials 3 --format jsonl").text), 3u);
}

}  // namespace
