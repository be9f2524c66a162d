// The core version names the semantic version and the hash of the core's sources
// (cmake/CoreSourceHash.cmake; tests/core/core_source_hash_test.cmake checks that the hash
// follows every edit of a source).

#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "bikeofc/core/build_info.hpp"

namespace bikeofc::core {
namespace {

TEST(CoreVersion, IsTheSemanticVersionPlusTheSourceHash) {
  const std::string version = core_version();
  EXPECT_EQ(version, std::string(core_semantic_version()) + "+" + core_source_hash());
  EXPECT_TRUE(std::regex_match(core_source_hash(), std::regex("[0-9a-f]{16}")))
      << core_source_hash();
  EXPECT_TRUE(std::regex_match(core_semantic_version(), std::regex("[0-9]+\\.[0-9]+\\.[0-9]+")))
      << version;
}

}  // namespace
}  // namespace bikeofc::core
