// DDS Security (config/dds/secure.xml with a PKI from scripts/make-test-pki): a client with
// valid credentials is served, one whose permissions do not cover the query topic is refused,
// and a participant without security sees nothing. Prints the start-up cost of security: the
// wall time of `sherlock status` (a fresh process: participant, handshake, discovery, one
// sample) against a secure daemon and against a plain one.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "../integration/daemon_process.h"

namespace sherlock {
namespace {

using testing::BinaryPath;
using testing::ChildProcess;
using testing::TestDomain;
using Clock = std::chrono::steady_clock;

const std::string kSecureXml = std::string(SHERLOCK_SOURCE_DIR) + "/config/dds/secure.xml";

class SecurityTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    char path[] = "/tmp/sherlock-pki-XXXXXX";
    pki_ = mkdtemp(path);
    std::string out;
    ASSERT_EQ(
        testing::RunCommand(
            {"/bin/bash", std::string(SHERLOCK_SOURCE_DIR) + "/scripts/make-test-pki", pki_}, out),
        0)
        << out;
    config_ = pki_ + "/sherlockd.yaml";
    std::ofstream(config_) << "source: {type: scene, scene: breakfast, cached_frames: 2}\n"
                              "pipeline: preprocessing\nrate_hz: 5\n";
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(pki_); }

  static std::vector<std::string> Secure(const std::string& identity) {
    return {"SHERLOCK_DDS_CONFIG=" + kSecureXml, "SHERLOCK_PKI_DIR=" + pki_,
            "SHERLOCK_DDS_IDENTITY=" + identity};
  }
  // Runs the CLI with `env`; returns its exit code; output and wall time in the arguments.
  static int Cli(const std::vector<std::string>& args, const std::vector<std::string>& env,
                 std::string& out, double* seconds = nullptr) {
    std::vector<std::string> argv{BinaryPath("sherlock")};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto start = Clock::now();
    ChildProcess p(argv, env);
    const int status = p.Wait(60000);
    if (seconds) *seconds = std::chrono::duration<double>(Clock::now() - start).count();
    out = p.Output();
    return status == -1 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  // Waits until `sherlock status` answers with `env`.
  static bool WaitUntilServing(int domain, const std::vector<std::string>& env) {
    std::string out;
    for (int i = 0; i < 40; ++i) {
      if (Cli({"status", "--domain", std::to_string(domain)}, env, out) == 0) return true;
    }
    return false;
  }
  static double MedianStatusSeconds(int domain, const std::vector<std::string>& env) {
    std::vector<double> t;
    std::string out;
    for (int i = 0; i < 5; ++i) {
      double s = 0;
      EXPECT_EQ(Cli({"status", "--domain", std::to_string(domain)}, env, out, &s), 0) << out;
      t.push_back(s);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
  }

  static inline std::string pki_, config_;
};

TEST_F(SecurityTest, APermittedClientIsServedARestrictedOneRefusedAPlainOneSeesNothing) {
  const int domain = TestDomain();
  const std::string d = std::to_string(domain);
  ChildProcess daemon({BinaryPath("sherlockd"), "--config", config_, "--domain", d},
                      Secure("daemon"));
  ASSERT_TRUE(WaitUntilServing(domain, Secure("client"))) << daemon.Output();

  // Served: exit 0 (objects) or 1 (served, nothing matched: the preprocessing pipeline makes
  // no object hypotheses); 2 and 3 mean refused or unreachable.
  std::string out;
  const int permitted =
      Cli({"query", "--domain", d, "--timeout-ms", "20000", "(detect (an object))"},
          Secure("client"), out);
  EXPECT_TRUE(permitted == 0 || permitted == 1) << permitted << ": " << out;

  // Permissions that do not cover sherlock_query: the CLI cannot even make the topic's writer.
  const int restricted =
      Cli({"query", "--domain", d, "--timeout-ms", "3000", "(detect (an object))"},
          Secure("restricted"), out);
  EXPECT_TRUE(restricted != 0 && restricted != 1) << restricted << ": " << out;
  EXPECT_EQ(out.find("(an object"), std::string::npos) << out;
  std::printf("restricted client: exit %d: %s\n", restricted, out.c_str());

  // No security at all: the secure daemon is invisible.
  EXPECT_EQ(Cli({"query", "--domain", d, "--timeout-ms", "3000", "(detect (an object))"}, {}, out),
            3)
      << out;
  EXPECT_NE(out.find("no sherlockd found"), std::string::npos) << out;
  EXPECT_TRUE(daemon.running());
}

TEST_F(SecurityTest, StartUpCostOfSecurity) {
  const int secure_domain = TestDomain();
  const int plain_domain = TestDomain(1);
  ChildProcess secure(
      {BinaryPath("sherlockd"), "--config", config_, "--domain", std::to_string(secure_domain)},
      Secure("daemon"));
  ChildProcess plain(
      {BinaryPath("sherlockd"), "--config", config_, "--domain", std::to_string(plain_domain)});
  ASSERT_TRUE(WaitUntilServing(secure_domain, Secure("client"))) << secure.Output();
  ASSERT_TRUE(WaitUntilServing(plain_domain, {})) << plain.Output();
  const double with = MedianStatusSeconds(secure_domain, Secure("client"));
  const double without = MedianStatusSeconds(plain_domain, {});
  std::printf(
      "sherlock status, median of 5 fresh processes: %.3f s with DDS Security, %.3f s "
      "without: security costs %.3f s at start-up\n",
      with, without, with - without);
  EXPECT_GT(with, without);  // the handshake is not free; if it were, security would be off
}

}  // namespace
}  // namespace sherlock
