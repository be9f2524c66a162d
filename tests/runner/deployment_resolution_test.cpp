// How a process finds its deployment (protocol/deployment.hpp): the command line, then
// $BIKEOFC_ENV, the name's file, a bare domain, the per-user default; with nothing, a user
// error that says how to name one. And the identity's DDS side: the discovery tag and
// every partition come from the name.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "bikeofc/protocol/deployment.hpp"
#include "bikeofc/protocol/endpoints.hpp"
#include "runner_harness.hpp"

extern char** environ;

namespace bikeofc::protocol {
namespace {

class DeploymentResolution : public ::testing::Test {
 protected:
  void SetUp() override {
    // Nothing of the caller's environment may decide the outcome.
    std::vector<std::string> names;
    for (char** entry = environ; *entry; ++entry) {
      const std::string variable(*entry);
      const std::string name = variable.substr(0, variable.find('='));
      if (name.rfind("BIKEOFC_", 0) == 0 || name == "CYCLONEDDS_URI" || name == "XDG_CONFIG_HOME") {
        names.push_back(name);
      }
    }
    for (const auto& name : names) unsetenv(name.c_str());
    setenv("HOME", dir_.path().c_str(), 1);
    setenv("BIKEOFC_CONFIG_DIR", (dir_.path() / "etc").c_str(), 1);
    setenv("BIKEOFC_DEPLOY_DIR", BIKEOFC_TEST_DEPLOY_DIR, 1);
    std::filesystem::create_directories(dir_.path() / "etc");
  }

  /// An environment file of a deployment on loopback, as deploy/bikeofc.env would be.
  std::string write_env_file(const std::filesystem::path& path, const std::string& name,
                             int domain) const {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path)
        << "# test deployment\nBIKEOFC_DEPLOYMENT=" << name << "\nBIKEOFC_DOMAIN=" << domain
        << "\nBIKEOFC_DDS_INTERFACE=lo\nBIKEOFC_DDS_PEERS=\"127.0.0.1\"\nBIKEOFC_INSECURE=true\n";
    return path.string();
  }

  testing::TempDir dir_;
};

std::string message_of(const DeploymentChoice& choice) {
  try {
    resolve_deployment(choice);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

TEST_F(DeploymentResolution, NothingNamedIsAUserErrorThatSaysHowToNameOne) {
  const std::string message = message_of({});
  EXPECT_NE(message.find("no bikeofc deployment named"), std::string::npos) << message;
  EXPECT_NE(message.find("--deployment NAME"), std::string::npos) << message;
  EXPECT_NE(message.find("BIKEOFC_DEPLOYMENT"), std::string::npos) << message;
  EXPECT_NE(message.find("BIKEOFC_ENV"), std::string::npos) << message;
  EXPECT_NE(message.find("default.env"), std::string::npos) << message;
}

TEST_F(DeploymentResolution, ADomainAloneIsTheUnnamedDeploymentOnIt) {
  const Deployment deployment = resolve_deployment({.name = std::nullopt, .domain = 7});
  EXPECT_EQ(deployment.name, unnamed_deployment);
  EXPECT_EQ(deployment.domain, 7u);
}

TEST_F(DeploymentResolution, TheCommandLineWinsOverTheEnvironment) {
  setenv("BIKEOFC_DEPLOYMENT", "from-environment", 1);
  setenv("BIKEOFC_DOMAIN", "9", 1);
  setenv("CYCLONEDDS_URI", "file:///some/config.xml", 1);
  const Deployment deployment = resolve_deployment({.name = "from-options", .domain = 11});
  EXPECT_EQ(deployment.name, "from-options");
  EXPECT_EQ(deployment.domain, 11u);
  EXPECT_EQ(deployment.dds_uri, "file:///some/config.xml");
  const Deployment from_environment = resolve_deployment({});
  EXPECT_EQ(from_environment.name, "from-environment");
  EXPECT_EQ(from_environment.domain, 9u);
}

TEST_F(DeploymentResolution, ANameFindsItsEnvironmentFileAndItsCycloneConfiguration) {
  const std::string file = write_env_file(dir_.path() / "etc" / "lab-x.env", "lab-x", 42);
  const Deployment deployment = resolve_deployment({.name = "lab-x", .domain = std::nullopt});
  EXPECT_EQ(deployment.name, "lab-x");
  EXPECT_EQ(deployment.domain, 42u);
  EXPECT_EQ(deployment.source, file);
  // Composed by bikeofc-launch, as for the services: the multi-host file and the peers.
  EXPECT_NE(deployment.dds_uri.find("cyclonedds-multihost.xml"), std::string::npos)
      << deployment.dds_uri;
  EXPECT_NE(deployment.dds_uri.find("<Peer address=\"127.0.0.1\"/>"), std::string::npos)
      << deployment.dds_uri;
  // The file's settings are in the environment, for Cyclone's ${BIKEOFC_DDS_INTERFACE}.
  EXPECT_STREQ(std::getenv("BIKEOFC_DDS_INTERFACE"), "lo");
}

TEST_F(DeploymentResolution, BikeofcEnvNamesTheFileAndTheCommandLineStillWins) {
  setenv("BIKEOFC_ENV", write_env_file(dir_.path() / "mine.env", "mine", 33).c_str(), 1);
  EXPECT_EQ(resolve_deployment({}).name, "mine");
  EXPECT_EQ(resolve_deployment({}).domain, 33u);
  EXPECT_EQ(resolve_deployment({.name = std::nullopt, .domain = 34}).domain, 34u);
}

TEST_F(DeploymentResolution, ThePerUserDefaultFileServesWhenNothingElseNamesOne) {
  write_env_file(dir_.path() / ".config" / "bikeofc" / "default.env", "personal", 44);
  const Deployment deployment = resolve_deployment({});
  EXPECT_EQ(deployment.name, "personal");
  EXPECT_EQ(deployment.domain, 44u);
}

TEST_F(DeploymentResolution, ANameWithoutFileOrDomainIsRefusedNamingWhatIsMissing) {
  const std::string message = message_of({.name = "nowhere", .domain = std::nullopt});
  EXPECT_NE(message.find("nowhere.env"), std::string::npos) << message;
  EXPECT_NE(message.find("--domain"), std::string::npos) << message;
}

TEST_F(DeploymentResolution, BadNamesAndDomainsAreRefusedNamingTheSetting) {
  EXPECT_NE(message_of({.name = "a b", .domain = 1}).find("--deployment = 'a b'"),
            std::string::npos);
  EXPECT_NE(message_of({.name = "x<y", .domain = 1}).find("letters, digits"), std::string::npos);
  setenv("BIKEOFC_DOMAIN", "233", 1);
  EXPECT_NE(message_of({}).find("BIKEOFC_DOMAIN = '233': must be a DDS domain id in [0, 232]"),
            std::string::npos)
      << message_of({});
}

TEST_F(DeploymentResolution, TheTagAndEveryPartitionComeFromTheName) {
  Deployment deployment;
  deployment.name = "lab-a";
  deployment.dds_uri = "file:///x.xml";
  EXPECT_EQ(deployment.discovery_tag(), "lab-a");
  EXPECT_EQ(deployment.partition(), "bikeofc/lab-a");
  EXPECT_EQ(deployment.partition(partition_for_worker("w1")), "bikeofc/lab-a/worker/w1");
  EXPECT_EQ(deployment.cyclone_config(),
            "file:///x.xml,<CycloneDDS><Domain "
            "id=\"any\"><Discovery><Tag>lab-a</Tag></Discovery></Domain></CycloneDDS>");
}

TEST_F(DeploymentResolution, EachPrivateRunHasAFreshNameOnLoopbackOnly) {
  const Deployment first = private_run_deployment(185), second = private_run_deployment(185);
  EXPECT_NE(first.name, second.name);
  EXPECT_EQ(first.name.rfind("run-", 0), 0u);
  EXPECT_NE(first.dds_uri.find("cyclonedds-loopback.xml"), std::string::npos);
  setenv("CYCLONEDDS_URI", "file:///elsewhere.xml", 1);
  EXPECT_NE(private_run_deployment(185).dds_uri.find("cyclonedds-loopback.xml"), std::string::npos);
}

}  // namespace
}  // namespace bikeofc::protocol
