// The container's files, checked where Docker does not run: the compose file is well formed
// and names things that exist, the Dockerfile takes the install script's path, the image's
// daemon config loads, and every DDS config under config/dds is accepted by Cyclone.

#include <dds/dds.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "server/daemon/daemon_config.h"

namespace sherlock {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = SHERLOCK_SOURCE_DIR;
const fs::path kDocker = kSource / "docker";

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// "source:target[:mode]" of a compose volume entry; a source may be "${VAR:-default}".
std::pair<std::string, std::string> SplitVolume(const std::string& entry) {
  const size_t after_source = entry.rfind("${", 0) == 0 ? entry.find('}') + 1 : 0;
  const size_t colon = entry.find(':', after_source);
  const size_t second = entry.find(':', colon + 1);
  return {entry.substr(0, colon),
          entry.substr(colon + 1,
                       second == std::string::npos ? std::string::npos : second - colon - 1)};
}

TEST(DeployFilesTest, TheComposeFileIsWellFormedAndNamesWhatExists) {
  const YAML::Node compose = YAML::LoadFile((kDocker / "compose.yaml").string());
  ASSERT_TRUE(compose["services"].IsMap());
  const YAML::Node daemon = compose["services"]["sherlockd"];
  const YAML::Node client = compose["services"]["client"];
  ASSERT_TRUE(daemon.IsMap());
  ASSERT_TRUE(client.IsMap());
  const std::set<std::string> known{
      "build",   "image",    "command",     "restart",           "environment",
      "volumes", "networks", "stop_signal", "stop_grace_period", "depends_on"};
  for (const auto& service : compose["services"]) {
    for (const auto& key : service.second) {
      EXPECT_EQ(known.count(key.first.as<std::string>()), 1u)
          << service.first << ": unexpected key " << key.first;
    }
  }
  EXPECT_TRUE(fs::exists(kDocker / daemon["build"]["context"].as<std::string>() /
                         daemon["build"]["dockerfile"].as<std::string>()));
  EXPECT_EQ(daemon["restart"].as<std::string>(), "unless-stopped");
  EXPECT_EQ(client["image"].as<std::string>(), daemon["image"].as<std::string>());
  EXPECT_EQ(client["depends_on"][0].as<std::string>(), "sherlockd");

  std::map<std::string, std::string> mounts;  // target -> source
  for (const auto& v : daemon["volumes"]) {
    const auto [source, target] = SplitVolume(v.as<std::string>());
    mounts[target] = source;
  }
  ASSERT_EQ(mounts.count("/opt/sherlock/share/sherlock/config"), 1u);
  ASSERT_EQ(mounts.count("/data"), 1u);
  // The data folder is "${SHERLOCK_DATA:-default}": the default is the checkout's shared data.
  EXPECT_EQ(mounts["/data"], "${SHERLOCK_DATA:-../../shared/data}");
  ASSERT_EQ(mounts.count("/var/lib/sherlock"), 1u);
  EXPECT_TRUE(fs::is_directory(kDocker / mounts["/opt/sherlock/share/sherlock/config"]));
  EXPECT_TRUE(fs::is_regular_file(kDocker / mounts["/etc/sherlock/sherlockd.yaml"]));
  EXPECT_TRUE(compose["volumes"][mounts["/var/lib/sherlock"]].IsDefined())
      << "the state volume is not declared";

  for (const auto& service : {daemon, client}) {
    const std::string profile = service["environment"]["SHERLOCK_DDS_PROFILE"].as<std::string>();
    EXPECT_TRUE(fs::is_regular_file(kSource / "config/dds" / (profile + ".xml"))) << profile;
    EXPECT_TRUE(service["environment"]["SHERLOCK_DDS_INTERFACE"].IsDefined());
    for (const auto& n : service["networks"]) {
      EXPECT_TRUE(compose["networks"][n.as<std::string>()].IsDefined()) << n;
    }
  }
  // Each side's unicast peer is a service of the file.
  EXPECT_TRUE(compose["services"][client["environment"]["SHERLOCK_DDS_PEER"].as<std::string>()]
                  .IsDefined());
  EXPECT_TRUE(compose["services"][daemon["environment"]["SHERLOCK_DDS_PEER"].as<std::string>()]
                  .IsDefined());
}

TEST(DeployFilesTest, TheImageIsBuiltByTheInstallScriptAndRunsTheEntrypoint) {
  const std::string dockerfile = Read(kDocker / "Dockerfile");
  EXPECT_NE(dockerfile.find("FROM debian:12 AS build"), std::string::npos);
  EXPECT_NE(dockerfile.find("FROM debian:12-slim AS runtime"), std::string::npos);
  EXPECT_NE(dockerfile.find("RUN bash scripts/install-deps\n"), std::string::npos);
  EXPECT_NE(dockerfile.find("install-deps --runtime"), std::string::npos);
  EXPECT_NE(dockerfile.find("RUN scripts/build release"), std::string::npos);
  EXPECT_NE(dockerfile.find("COPY docker/entrypoint.sh"), std::string::npos);
  EXPECT_NE(dockerfile.find("ENTRYPOINT [\"sherlock-entrypoint\"]"), std::string::npos);
  // No package is named anywhere but in scripts/install-deps.
  EXPECT_EQ(dockerfile.find("apt-get install"), std::string::npos);
  // CI installs with the same script, without options.
  EXPECT_NE(Read(kSource / "scripts/test").find("stage \"install\" scripts/install-deps\n"),
            std::string::npos);
}

TEST(DeployFilesTest, TheImagesDaemonConfigLoads) {
  auto config = LoadDaemonConfig((kDocker / "sherlockd.yaml").string());
  ASSERT_TRUE(config.ok()) << config.status().ToString();
  EXPECT_EQ(config->source.type, "scene");
}

TEST(DeployFilesTest, CycloneAcceptsEveryDdsConfig) {
  setenv("SHERLOCK_DDS_INTERFACE", "lo", 1);
  setenv("SHERLOCK_DDS_PEER", "127.0.0.1", 1);
  int domain = 200;
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "config/dds")) {
    if (entry.path().extension() != ".xml" || entry.path().stem() == "secure") continue;
    const std::string uri = "file://" + entry.path().string();
    const dds_entity_t d = dds_create_domain(static_cast<dds_domainid_t>(domain), uri.c_str());
    EXPECT_GT(d, 0) << entry.path() << ": " << dds_strretcode(d);
    const dds_entity_t p =
        dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    EXPECT_GT(p, 0) << entry.path();
    dds_delete(d);
    ++domain;
    ++checked;
  }
  EXPECT_GE(checked, 2);
  // A wrong interface is refused, not silently replaced by another card.
  setenv("SHERLOCK_DDS_INTERFACE", "no-such-if0", 1);
  const std::string uri = "file://" + (kSource / "config/dds/unicast-peers.xml").string();
  const dds_entity_t d = dds_create_domain(230 - 1, uri.c_str());
  EXPECT_LT(d, 0);
}

}  // namespace
}  // namespace sherlock
