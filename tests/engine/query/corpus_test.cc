// The fuzzer's seed corpus holds every example query of these tests, one file each.
// SHERLOCK_WRITE_CORPUS=1 ./query_test --gtest_filter='Corpus*' rewrites it from the tables.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/engine/query/examples.h"

namespace sherlock::query::testing {

std::string CorpusDirectory() {
  return std::string(SHERLOCK_SOURCE_DIR) + "/tests/fuzz/corpus/query";
}

namespace {

std::vector<std::pair<std::string, std::string>> AllExamples() {
  std::vector<std::pair<std::string, std::string>> all;
  for (const auto& e : PaperExamples()) all.emplace_back(e.name, e.text);
  for (const auto& e : GrammarExamples()) all.emplace_back(e.name, e.text);
  for (const auto& e : ErrorExamples()) all.emplace_back(e.name, e.text);
  return all;
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

TEST(CorpusTest, NamesAreUnique) {
  std::set<std::string> names;
  for (const auto& [name, text] : AllExamples()) EXPECT_TRUE(names.insert(name).second) << name;
}

TEST(CorpusTest, EveryExampleHasASeedFile) {
  const std::filesystem::path directory = CorpusDirectory();
  if (std::getenv("SHERLOCK_WRITE_CORPUS") != nullptr) {
    std::filesystem::create_directories(directory);
    for (const auto& [name, text] : AllExamples()) {
      std::ofstream(directory / name, std::ios::binary) << text;
    }
  }
  for (const auto& [name, text] : AllExamples()) {
    const std::filesystem::path path = directory / name;
    ASSERT_TRUE(std::filesystem::exists(path))
        << path << " is missing; run with SHERLOCK_WRITE_CORPUS=1";
    EXPECT_EQ(ReadFile(path), text) << path;
  }
}

}  // namespace
}  // namespace sherlock::query::testing
