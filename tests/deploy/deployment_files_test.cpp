// The deployment files themselves (deploy/): the launcher refuses incomplete settings
// with a message naming the setting, composes the DDS configuration the multi-host tests
// run with, and deploy/install-host lays out exactly the paths the systemd units start
// (and systemd-analyze accepts the units, where systemd is installed). No network
// namespaces needed.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "network_lab.hpp"
#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

namespace fs = std::filesystem;

const std::string launcher = BIKEOFC_TEST_DEPLOY_DIR "/bin/bikeofc-launch";
const std::string shipped_env = BIKEOFC_TEST_DEPLOY_DIR "/bikeofc.env";

/// `env -i` keeps the test's own environment (and a developer's BIKEOFC_* variables) out.
CapturedCommand launch(const std::vector<std::string>& settings,
                       const std::vector<std::string>& arguments) {
  std::vector<std::string> argv{"/usr/bin/env", "-i", "PATH=/usr/sbin:/usr/bin:/sbin:/bin"};
  argv.insert(argv.end(), settings.begin(), settings.end());
  argv.push_back(launcher);
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return capture_command(argv);
}

struct BadSetting {
  std::string name;
  std::vector<std::string> settings;
  std::string message;  // must appear in the launcher's error
};
void PrintTo(const BadSetting& bad, std::ostream* out) { *out << bad.name; }

class LauncherBadSetting : public ::testing::TestWithParam<BadSetting> {};

TEST_P(LauncherBadSetting, ExitsTwoNamingTheSetting) {
  std::vector<std::string> settings{"BIKEOFC_DDS_INTERFACE=lo", "BIKEOFC_WORKER=/bin/true",
                                    "BIKEOFC_INSECURE=true"};
  settings.insert(settings.end(), GetParam().settings.begin(), GetParam().settings.end());
  const CapturedCommand run = launch(settings, {shipped_env, "worker"});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(GetParam().message), std::string::npos) << run.output;
}

INSTANTIATE_TEST_SUITE_P(
    Settings, LauncherBadSetting,
    ::testing::Values(
        BadSetting{"DomainOutOfRange", {"BIKEOFC_DOMAIN=233"}, "BIKEOFC_DOMAIN = '233'"},
        BadSetting{"NoSuchInterface",
                   {"BIKEOFC_DDS_INTERFACE=nosuch0"},
                   "BIKEOFC_DDS_INTERFACE = 'nosuch0'"},
        BadSetting{"NothingToDiscover", {"BIKEOFC_DDS_PEERS="}, "BIKEOFC_DDS_PEERS is empty"},
        BadSetting{"NoDeploymentName", {"BIKEOFC_DEPLOYMENT="}, "BIKEOFC_DEPLOYMENT is not set"},
        BadSetting{"BadMulticast", {"BIKEOFC_DDS_MULTICAST=yes"}, "BIKEOFC_DDS_MULTICAST = 'yes'"},
        BadSetting{"IncompleteSecurityBundle",
                   {"BIKEOFC_SECURITY_DIR=/nonexistent"},
                   "no identity_ca.pem"},
        BadSetting{"NoSecurityUnlessSaidInsecure",
                   {"BIKEOFC_INSECURE=false"},
                   "BIKEOFC_SECURITY_DIR is not set"},
        BadSetting{"BadInsecure", {"BIKEOFC_INSECURE=yes"}, "BIKEOFC_INSECURE = 'yes'"},
        BadSetting{"NoThreads", {"BIKEOFC_WORKER_THREADS=0"}, "BIKEOFC_WORKER_THREADS = '0'"},
        BadSetting{
            "BadPeer", {"BIKEOFC_DDS_PEERS=10.0.0.1 <Peer/>"}, "BIKEOFC_DDS_PEERS: '<Peer/>'"},
        BadSetting{"MissingDdsConfig",
                   {"BIKEOFC_DDS_CONFIG=/nonexistent.xml"},
                   "cannot read the DDS configuration /nonexistent.xml"}),
    [](const auto& info) { return info.param.name; });

TEST(DeploymentFiles, EnvironmentFileIsParsedNotExecuted) {
  TempDir dir;
  const fs::path env = dir.path() / "bad.env";
  std::ofstream(env) << "BIKEOFC_DOMAIN=3\nBIKEOFC_DEPLOYMENT=$(touch "
                     << (dir.path() / "ran").string() << ")\n";
  const CapturedCommand run = launch({"BIKEOFC_DDS_INTERFACE=lo"}, {env.string(), "show"});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("bad.env:2"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir.path() / "ran"));
}

TEST(DeploymentFiles, LauncherComposesTheMultiHostConfigurationWithPeersAndSecurity) {
  TempDir dir;
  for (const char* file : {"identity_ca.pem", "identity.pem", "identity_key.pem",
                           "permissions_ca.pem", "governance.p7s", "permissions.p7s"}) {
    std::ofstream(dir.path() / file) << "placeholder\n";
  }
  const CapturedCommand shown =
      launch({"BIKEOFC_DDS_INTERFACE=lo", "BIKEOFC_DDS_PEERS=10.0.0.1, coordinator.lab",
              "BIKEOFC_SECURITY_DIR=" + dir.path().string()},
             {shipped_env, "show"});
  ASSERT_EQ(shown.exit_code, 0) << shown.output;
  const std::string expected =
      std::string("CYCLONEDDS_URI=file://") + BIKEOFC_TEST_DEPLOY_DIR +
      "/cyclonedds-multihost.xml,<CycloneDDS><Domain id=\"any\"><Discovery><Peers>"
      "<Peer address=\"10.0.0.1\"/><Peer address=\"coordinator.lab\"/></Peers></Discovery>"
      "</Domain></CycloneDDS>,file://" BIKEOFC_TEST_DEPLOY_DIR "/cyclonedds-security.xml\n";
  EXPECT_NE(shown.output.find(expected), std::string::npos) << shown.output;
  // The shipped file's values, where the environment does not override them.
  EXPECT_NE(shown.output.find("BIKEOFC_DDS_LEASE=2 s\n"), std::string::npos) << shown.output;
  EXPECT_NE(shown.output.find("BIKEOFC_DOMAIN=17\n"), std::string::npos) << shown.output;
}

TEST(DeploymentFiles, InstallHostLaysOutWhatTheSystemdUnitsStart) {
  TempDir root;
  const CapturedCommand installed =
      capture_command({BIKEOFC_TEST_DEPLOY_DIR "/install-host", BIKEOFC_TEST_BUILD_DIR, "--root",
                       root.path().string()});
  ASSERT_EQ(installed.exit_code, 0) << installed.output;
  for (const char* unit : {"bikeofc-coordinator@.service", "bikeofc-worker@.service"}) {
    const fs::path path = root.path() / "etc/systemd/system" / unit;
    ASSERT_TRUE(fs::exists(path)) << path;
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    std::smatch exec;
    const std::string unit_text = text.str();
    ASSERT_TRUE(std::regex_search(unit_text, exec,
                                  std::regex("\nExecStart=(\\S+) /etc/bikeofc/%i\\.env (\\w+)\n")))
        << unit_text;
    // The launcher mode the tests run: "coordinator" in the coordinator's unit, and so on.
    EXPECT_EQ("bikeofc-" + exec[2].str() + "@.service", unit);
    const fs::path started = root.path() / exec[1].str().substr(1);
    EXPECT_TRUE(fs::exists(started)) << started;
    EXPECT_EQ(::access(started.c_str(), X_OK), 0) << started;
  }
  // systemd's own check of the units (keys, ExecStart within the root), where systemd is
  // installed; it needs the system's units (sysinit.target...) inside the root too.
  if (::access("/usr/bin/systemd-analyze", X_OK) == 0 && fs::is_directory("/lib/systemd/system")) {
    fs::create_directories(root.path() / "usr/lib/systemd");
    fs::copy("/lib/systemd/system", root.path() / "usr/lib/systemd/system",
             fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    const CapturedCommand verified =
        capture_command({"/usr/bin/systemd-analyze", "verify", "--root=" + root.path().string(),
                         "bikeofc-coordinator@lab-a.service", "bikeofc-worker@lab-a.service"});
    EXPECT_EQ(verified.exit_code, 0) << verified.output;
    EXPECT_EQ(verified.output, "") << "systemd-analyze verify complains";
  } else {
    std::cout << "systemd-analyze not installed: the units' syntax is not checked here\n";
  }
  for (const char* program : {"bikeofc-coordinator", "bikeofc-worker", "bikeofc"}) {
    EXPECT_EQ(::access((root.path() / "usr/local/bin" / program).c_str(), X_OK), 0) << program;
  }
  // The installed launcher finds the installed XML files beside itself.
  const std::string installed_launcher =
      (root.path() / "usr/local/share/bikeofc/deploy/bin/bikeofc-launch").string();
  const CapturedCommand shown = capture_command(
      {"/usr/bin/env", "-i", "PATH=/usr/bin:/bin", "BIKEOFC_DDS_INTERFACE=lo",
       "BIKEOFC_INSECURE=true", installed_launcher,
       (root.path() / "usr/local/share/bikeofc/deploy/bikeofc.env").string(), "show"});
  ASSERT_EQ(shown.exit_code, 0) << shown.output;
  EXPECT_NE(shown.output.find("CYCLONEDDS_URI=file://" + root.path().string() +
                              "/usr/local/share/bikeofc/deploy/cyclonedds-multihost.xml,"),
            std::string::npos)
      << shown.output;
}

TEST(DeploymentFiles, InstallHostWithRootAloneShowsItsUsage) {
  TempDir root;
  const CapturedCommand run = capture_command(
      {BIKEOFC_TEST_DEPLOY_DIR "/install-host", "--root", (root.path() / "r").string()});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("deploy/install-host BUILD_DIR [--root DIR]"), std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("unbound variable"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(root.path() / "r"));
}

TEST(DeploymentFiles, InstallHostChecksTheSecurityBundleBeforeInstallingAnything) {
  TempDir dir;
  const fs::path bundle = dir.path() / "bundle";
  fs::create_directories(bundle);
  std::ofstream(bundle / "identity_ca.pem") << "not all of a bundle\n";
  const fs::path root = dir.path() / "root";
  const CapturedCommand run = capture_command(
      {BIKEOFC_TEST_DEPLOY_DIR "/install-host", BIKEOFC_TEST_BUILD_DIR, "--deployment", "lab-a",
       "--security", bundle.string(), "--root", root.string()});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(bundle.string() + " has no identity.pem"), std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(root / "usr/local/bin")) << "installed before checking the bundle";
  EXPECT_FALSE(fs::exists(root / "etc")) << "installed before checking the bundle";
}

}  // namespace
}  // namespace bikeofc::testing
