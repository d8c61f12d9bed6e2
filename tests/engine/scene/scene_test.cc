#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "engine/scene/builtin_scenes.h"
#include "engine/scene/color_words.h"
#include "engine/scene/scene_yaml.h"

namespace sherlock {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(BuiltinScenes, EmbeddedCopiesEqualTheConfigFiles) {
  ASSERT_EQ(BuiltinSceneNames().size(), 3u);
  for (const std::string& name : BuiltinSceneNames()) {
    const std::string path = std::string(SHERLOCK_SOURCE_DIR) + "/config/scenes/" + name + ".yaml";
    const std::string file = ReadFile(path);
    ASSERT_FALSE(file.empty()) << path << " is missing";
    auto embedded = BuiltinSceneYaml(name);
    ASSERT_TRUE(embedded.ok()) << embedded.status();
    EXPECT_EQ(std::string(*embedded), file)
        << "engine/scene/builtin_scenes.cc is out of date with " << path;
    auto scene = LoadBuiltinScene(name);
    ASSERT_TRUE(scene.ok()) << scene.status();
    EXPECT_EQ(scene->name, name);
    EXPECT_FALSE(scene->objects.empty());
  }
  EXPECT_EQ(BuiltinSceneYaml("kitchen").status().message(),
            "no built-in scene 'kitchen' (known: breakfast, chemistry-lab, supermarket-shelf)");
}

TEST(BuiltinScenes, BreakfastHasThePapersObjects) {
  auto scene = LoadBuiltinScene("breakfast");
  ASSERT_TRUE(scene.ok()) << scene.status();
  const auto find = [&](const std::string& id) { return scene->FindObject(id); };
  ASSERT_NE(find("cereal"), nullptr);
  EXPECT_EQ(find("cereal")->shape, "box");
  EXPECT_EQ(find("cereal")->color_word, "green");
  EXPECT_EQ(find("cereal")->size_class, "medium");
  EXPECT_EQ(find("cup")->shape, "round");
  EXPECT_EQ(find("cup")->size_class, "small");
  EXPECT_EQ(find("plate")->size_class, "big");
  EXPECT_EQ(find("knife")->shape, "flat");
  EXPECT_LE(find("knife")->extent_m.z(), 0.02);
  EXPECT_GE(find("knife")->extent_m.z(), 0.01);
  // The bowl stands on the plate: its base is the plate's top.
  const double plate_top = find("plate")->X_WO.translation().z() + 0.01;
  EXPECT_NEAR(find("bowl")->X_WO.translation().z() - 0.035, plate_top, 1e-9);
  EXPECT_NEAR(find("cereal")->X_WO.translation().z(), 0.85 + 0.225 / 2, 1e-9);
  EXPECT_FALSE(find("milk")->present);
  int drawers = 0, handles = 0;
  for (const auto& f : scene->furniture) {
    drawers += f.class_name == "DrawerFront";
    handles += f.class_name == "Handle";
  }
  EXPECT_EQ(drawers, 3);
  EXPECT_EQ(handles, 3);
}

TEST(BuiltinScenes, ShelfHasFacingsSeparatorsAndPriceTags) {
  auto scene = LoadBuiltinScene("supermarket-shelf");
  ASSERT_TRUE(scene.ok()) << scene.status();
  int cans = 0, tags = 0, separators = 0;
  for (const auto& o : scene->objects) cans += o.class_name == "Can";
  for (const auto& f : scene->furniture) {
    tags += f.class_name == "PriceTag";
    separators += f.class_name == "Separator";
  }
  EXPECT_EQ(cans, 5 + 3 + 1 + 4 + 2 + 5 + 3 + 2);  // rows: [5, 3, 1, 4, 2, 5, 3, 2]
  EXPECT_EQ(tags, 4 * 4);
  EXPECT_EQ(separators, 8 + 6 + 9 + 4 + 7);  // one more than the facings of each product
  ASSERT_NE(scene->FindObject("can#7"), nullptr);
  EXPECT_NEAR(scene->FindObject("can#7")->X_WO.translation().z(), 0.9 + 0.06, 1e-9);
  // A row is pushed to the back panel (y = 0.49): can#7's two cans, the front one first.
  ASSERT_NE(scene->FindObject("can#7/1"), nullptr);
  EXPECT_EQ(scene->FindObject("can#7/2"), nullptr);
  EXPECT_NEAR(scene->FindObject("can#7/1")->X_WO.translation().y(), 0.49 - 0.033, 1e-9);
  EXPECT_NEAR(scene->FindObject("can#7")->X_WO.translation().y(), 0.49 - 0.099, 1e-9);
}

TEST(SceneYaml, RowsNeedAShelfFloorAndOneCountPerFacing) {
  const std::string shelf =
      "name: s\nsupports:\n  - {id: shelf, kind: shelf, center: [0, 0.3], size: [1, 0.4], "
      "floors: [0.5]}\n  - {id: t, kind: table, center: [2, 0], size: [1, 1]}\nobjects:\n";
  auto bad_count = ParseSceneYaml(
      shelf +
          "  - {id: c, class: Can, kind: cylinder, color: red, diameter: 0.06, height: 0.1, "
          "at: [0, 0], on: shelf/0, facings: {count: 2, step: [0.1, 0], rows: [1]}}\n",
      "s.yaml");
  ASSERT_FALSE(bad_count.ok());
  EXPECT_EQ(bad_count.status().message(),
            "s.yaml: objects[0] (c).facings: 'rows' must be a list of `count` (2) numbers");
  auto on_table = ParseSceneYaml(
      shelf +
          "  - {id: c, class: Can, kind: cylinder, color: red, diameter: 0.06, height: 0.1, "
          "at: [2, 0], on: t, facings: {count: 1, step: [0.1, 0], rows: [2]}}\n",
      "s.yaml");
  ASSERT_FALSE(on_table.ok());
  EXPECT_EQ(on_table.status().message(),
            "s.yaml: objects[0] (c).facings: 'rows' needs the object on a shelf floor (on: "
            "shelf/k)");
}

TEST(SceneYaml, BadDescriptionsNameTheKey) {
  const auto error = [](const std::string& yaml) {
    return ParseSceneYaml(yaml, "test.yaml").status().message();
  };
  EXPECT_EQ(error("objects: []"), "test.yaml: missing key 'name'");
  EXPECT_EQ(error("name: x\nobjects:\n  - {id: a, class: A, kind: mug, color: red}"),
            "test.yaml: objects[0] (a): unknown kind 'mug' (known: box, cylinder, bottle, cup, "
            "bowl, plate, flat, glass)");
  EXPECT_EQ(error("name: x\nobjects:\n  - {id: a, class: A, kind: box, color: teal}"),
            "test.yaml: objects[0] (a): 'color': unknown colour word 'teal' (known: red, orange, "
            "yellow, green, cyan, blue, magenta, brown, white, grey, black)");
  EXPECT_EQ(error("name: x\nobjects:\n  - {id: a, class: A, kind: box, color: red, size: [1, 2]}"),
            "test.yaml: objects[0] (a): 'size' must be a list of 3 numbers");
  EXPECT_EQ(error("name: x\nobjects:\n  - {id: a, class: A, kind: cup, color: red, diameter: "
                  "0.1, height: 0.1, at: [0, 0], on: shelf}"),
            "test.yaml: objects[0] (a): 'on: shelf' names no support surface or earlier object");
  EXPECT_EQ(error("name: x\nsupports:\n  - {id: t, kind: desk, center: [0, 0], size: [1, 1]}"),
            "test.yaml: supports[0] (t): unknown kind 'desk' (known: table, shelf)");
  EXPECT_EQ(error("name: x\nepisode: {trajectory: []}"),
            "test.yaml: episode: 'trajectory' must be a list of {t, position, look_at} keyframes");
  EXPECT_FALSE(ParseSceneYaml("name: [unclosed", "test.yaml").ok());
  EXPECT_EQ(LoadSceneFile("/nonexistent/scene.yaml").status().message(),
            "scene description '/nonexistent/scene.yaml' not found");
}

TEST(ColorWords, EveryWordHasADistinctAlbedo) {
  for (const auto& a : ColorWords()) {
    for (const auto& b : ColorWords()) {
      if (a.word != b.word) {
        EXPECT_FALSE(a.rgb == b.rgb) << a.word << " " << b.word;
      }
    }
  }
  EXPECT_EQ(ColorOfWord("green")->g, 160);
}

}  // namespace
}  // namespace sherlock
