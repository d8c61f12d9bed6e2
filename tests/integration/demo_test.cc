// The README's run command, scripts/demo, in its non-interactive mode on this build: sherlockd on
// the built-in breakfast scene, the sample queries through the CLI, every one answered.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <string>
#include <vector>

#include "daemon_process.h"

namespace sherlock {
namespace {

using testing::ChildProcess;
using testing::TestDomain;

int CountOf(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(DemoTest, TheReadmeRunCommandAnswersEverySampleQuery) {
  std::vector<std::string> argv = {"/bin/bash", SHERLOCK_SOURCE_DIR "/scripts/demo"};
  // The default config as it is; a sanitized build (several times slower) gets the sanitizer's
  // rate and annotator budget, or its OrganizedClusters overruns the default 200 ms.
  if (testing::TimeScale() > 1) {
    argv.insert(argv.end(), {"--config", testing::WriteConfig(testing::LoopConfig(10))});
  }
  ChildProcess demo(argv, {"SHERLOCK_DEMO_EXIT=1", "SHERLOCK_DEMO_BUILD=" SHERLOCK_BINARY_DIR,
                           "SHERLOCK_DDS_DOMAIN=" + std::to_string(TestDomain())});
  const int status = demo.Wait(180000);
  const std::string out = demo.Output();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status << "\n" << out;
  EXPECT_NE(out.find("0 of 6 sample queries unanswered"), std::string::npos) << out;
  EXPECT_EQ(CountOf(out, "$ sherlock query '"), 6) << out;
  EXPECT_EQ(CountOf(out, "(exit code 3)"), 0) << out;
  // Answers from the scene: objects for every well-formed query (the demo waits until the belief
  // state has confirmed some), the green cereal box, the yellow cup among the round things, and
  // the knowledge base's error for the misspelt type.
  EXPECT_EQ(out.find("\n0 objects:"), std::string::npos) << out;
  EXPECT_NE(out.find("color=green, shape=box"), std::string::npos) << out;
  EXPECT_NE(out.find("color=yellow, shape=round"), std::string::npos) << out;
  EXPECT_NE(out.find("no class 'objekt' in the knowledge base\n(exit code 2)"), std::string::npos)
      << out;
}

}  // namespace
}  // namespace sherlock
