// docs/ARCHITECTURE.md's facts that the code decides, read from the code (issue 30 found 6
// of 10 stale: 48 registry entries where there were 90, schema 8 where it was 10, a kind
// "refused by the coordinator" that ran): the parameter registry's size and its sweepable
// share, the schema version and the compatible version, and every experiment kind.

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/spec/computation.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string& architecture() {
  static const std::string text = read_text(BIKEOFC_TEST_SOURCE_DIR "/docs/ARCHITECTURE.md");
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
  const std::string schema = read_text(BIKEOFC_TEST_SOURCE_DIR "/schemas/results.sql");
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

}  // namespace
