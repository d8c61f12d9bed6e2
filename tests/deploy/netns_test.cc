// Beyond loopback: config/dds/unicast-peers.xml across two network namespaces joined by a veth
// pair that the test makes and removes itself. The daemon runs in one namespace, the CLI in the
// other; each has its own 127.0.0.1, so only the chosen interface and unicast discovery connect
// them. Needs root (CAP_NET_ADMIN) and `ip netns`: without them the test FAILS, saying so,
// unless SHERLOCK_SKIP_NETNS=1 asks explicitly to skip it (a visible skip, never a pass).

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "../integration/daemon_process.h"

namespace sherlock {
namespace {

using testing::BinaryPath;
using testing::ChildProcess;
using testing::RunCommand;
using testing::TestDomain;

int Ip(const std::vector<std::string>& args, std::string& out) {
  std::vector<std::string> argv{"/usr/sbin/ip"};
  argv.insert(argv.end(), args.begin(), args.end());
  return RunCommand(argv, out);
}

// Two namespaces a and b, veth ends in each with 10.231.N.1 and .2; removed by the destructor.
class VethPair {
 public:
  VethPair() {
    const std::string id = std::to_string(getpid() % 100000);
    ns_a_ = "sherlock-" + id + "-a";
    ns_b_ = "sherlock-" + id + "-b";
    if_a_ = "shk" + id + "a";
    if_b_ = "shk" + id + "b";
    const std::string net = "10.231." + std::to_string(getpid() % 250) + ".";
    address_a_ = net + "1";
    address_b_ = net + "2";
    std::string out;
    const std::vector<std::vector<std::string>> steps{
        {"netns", "add", ns_a_},
        {"netns", "add", ns_b_},
        {"link", "add", if_a_, "type", "veth", "peer", "name", if_b_},
        {"link", "set", if_a_, "netns", ns_a_},
        {"link", "set", if_b_, "netns", ns_b_},
        {"-n", ns_a_, "addr", "add", address_a_ + "/24", "dev", if_a_},
        {"-n", ns_b_, "addr", "add", address_b_ + "/24", "dev", if_b_},
        {"-n", ns_a_, "link", "set", if_a_, "up"},
        {"-n", ns_b_, "link", "set", if_b_, "up"},
        {"-n", ns_a_, "link", "set", "lo", "up"},
        {"-n", ns_b_, "link", "set", "lo", "up"}};
    for (const auto& step : steps) {
      if (Ip(step, out) != 0) {
        error_ = "ip";
        for (const auto& a : step) error_ += " " + a;
        error_ += ": " + out;
        return;
      }
    }
  }
  ~VethPair() {
    std::string out;
    Ip({"netns", "del", ns_a_}, out);  // removing a namespace removes its veth end, and the pair
    Ip({"netns", "del", ns_b_}, out);
  }
  const std::string& error() const { return error_; }
  // argv that runs `command` inside namespace a or b.
  std::vector<std::string> In(bool a, const std::vector<std::string>& command) const {
    std::vector<std::string> argv{"/usr/sbin/ip", "netns", "exec", a ? ns_a_ : ns_b_};
    argv.insert(argv.end(), command.begin(), command.end());
    return argv;
  }
  std::string ns_a_, ns_b_, if_a_, if_b_, address_a_, address_b_;

 private:
  std::string error_;
};

std::string Setting(const std::string& name, const std::string& value) {
  return name + "=" + value;
}

int Exit(int status) {
  return status == -1 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(NetnsTest, DaemonAndClientInTwoNamespacesMeetOverUnicastPeersOnAChosenInterface) {
  if (const char* skip = std::getenv("SHERLOCK_SKIP_NETNS"); skip && std::string(skip) == "1") {
    GTEST_SKIP() << "SHERLOCK_SKIP_NETNS=1: the cross-namespace DDS test was asked not to run";
  }
  ASSERT_EQ(geteuid(), 0u) << "this test makes network namespaces and a veth pair: run it as "
                              "root (CI does), or set SHERLOCK_SKIP_NETNS=1 to skip it visibly";
  std::string out;
  ASSERT_EQ(Ip({"netns", "list"}, out), 0) << "`ip netns` does not work here: " << out;
  const VethPair veth;
  ASSERT_EQ(veth.error(), "") << "cannot build the namespaces";

  const std::string profile = std::string(SHERLOCK_SOURCE_DIR) + "/config/dds/unicast-peers.xml";
  char config[] = "/tmp/sherlockd-netns-XXXXXX";
  close(mkstemp(config));
  std::ofstream(config) << "source: {type: scene, scene: breakfast, cached_frames: 2}\n"
                           "pipeline: preprocessing\nrate_hz: 5\n";
  const std::string domain = std::to_string(TestDomain());
  // The daemon lists only its own address; the client lists the daemon's.
  ChildProcess daemon(veth.In(
      true,
      {"/usr/bin/env", Setting("SHERLOCK_DDS_CONFIG", profile),
       Setting("SHERLOCK_DDS_INTERFACE", veth.if_a_), Setting("SHERLOCK_DDS_PEER", veth.address_a_),
       BinaryPath("sherlockd"), "--config", config, "--domain", domain}));
  const std::vector<std::string> client_env{"/usr/bin/env", Setting("SHERLOCK_DDS_CONFIG", profile),
                                            Setting("SHERLOCK_DDS_INTERFACE", veth.if_b_),
                                            Setting("SHERLOCK_DDS_PEER", veth.address_a_),
                                            BinaryPath("sherlock")};
  auto client = [&](std::vector<std::string> args) {
    std::vector<std::string> command = client_env;
    command.insert(command.end(), args.begin(), args.end());
    return veth.In(false, command);
  };
  int code = -1;
  for (int attempt = 0; attempt < 30 && code != 0; ++attempt) {
    code = RunCommand(client({"status", "--domain", domain}), out);
  }
  ASSERT_EQ(code, 0) << out << "\ndaemon:\n" << daemon.Output();
  EXPECT_NE(out.find("loop:"), std::string::npos) << out;
  // Served: 0 (objects) or 1 (nothing matched: preprocessing makes no hypotheses).
  const int served = RunCommand(
      client({"query", "--domain", domain, "--timeout-ms", "20000", "(detect (an object))"}), out);
  EXPECT_TRUE(served == 0 || served == 1) << served << ": " << out;

  // With the loopback profile the client in b cannot reach a: the traffic above really
  // crossed the veth pair.
  EXPECT_EQ(RunCommand(veth.In(false, {BinaryPath("sherlock"), "status", "--domain", domain}), out),
            3)
      << out;
  EXPECT_EQ(Exit(daemon.Stop(SIGTERM, 15000)), 0) << daemon.Output();
  unlink(config);
}

}  // namespace
}  // namespace sherlock
