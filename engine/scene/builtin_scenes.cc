#include "engine/scene/builtin_scenes.h"

#include <map>

#include "engine/scene/scene_yaml.h"

namespace sherlock {
namespace {

// Copies of config/scenes/*.yaml, made by engine/scene/embed_scenes.py.
constexpr char kBreakfastYaml[] =
    R"yaml(# The paper's breakfast table: a kitchen counter with drawers below it, and on it a cereal box, a
# juice carton, a plate with a bowl on it, a cup, a knife and a spoon lying flat, and a glass.
# World frame: z up, metres; the counter's front faces -y, where the robot stands.
name: breakfast
seed: 7
camera: {position: [0.0, -0.55, 1.55], look_at: [0.0, 0.3, 0.85]}
room: {floor: grey, wall: white, back_wall_y: 0.62}
supports:
  - id: counter
    kind: table
    color: white
    center: [0.0, 0.3]
    size: [1.4, 0.6]
    height: 0.85
    drawers: {count: 3, color: white, handle_color: grey}
objects:
  - {id: cereal, class: CerealBox, kind: box, color: green, size: [0.155, 0.076, 0.225],
     at: [-0.38, 0.42], yaw_deg: 10}
  - {id: juice, class: JuiceCarton, kind: box, color: red, size: [0.07, 0.07, 0.25],
     at: [-0.2, 0.48], yaw_deg: -15}
  - {id: plate, class: Plate, kind: plate, color: white, diameter: 0.27, height: 0.02,
     at: [0.05, 0.3]}
  - {id: bowl, class: Bowl, kind: bowl, color: white, diameter: 0.16, height: 0.07,
     at: [0.05, 0.3], on: plate}
  - {id: cup, class: Cup, kind: cup, color: yellow, diameter: 0.08, height: 0.095,
     at: [0.32, 0.42], yaw_deg: 30}
  - {id: knife, class: Knife, kind: flat, color: blue, size: [0.02, 0.18, 0.012],
     at: [0.24, 0.22], yaw_deg: 5}
  - {id: spoon, class: Spoon, kind: flat, color: blue, size: [0.035, 0.16, 0.015],
     at: [-0.14, 0.2], yaw_deg: -10}
  - {id: glass, class: DrinkingGlass, kind: glass, color: white, diameter: 0.07, height: 0.12,
     at: [0.45, 0.25]}
  - {id: milk, class: MilkCarton, kind: box, color: blue, size: [0.07, 0.07, 0.2],
     at: [-0.05, 0.5], present: false}
episode:
  rate_hz: 10
  duration_s: 12
  exposure_s: 0.03
  trajectory:  # looking around the counter; a fast head move from 6.0 s to 6.2 s
    - {t: 0.0, position: [0.0, -0.55, 1.55], look_at: [0.0, 0.3, 0.85]}
    - {t: 3.0, position: [0.0, -0.55, 1.55], look_at: [-0.3, 0.3, 0.85]}
    - {t: 6.0, position: [0.0, -0.55, 1.55], look_at: [0.0, 0.3, 0.85]}
    - {t: 6.2, position: [0.0, -0.55, 1.55], look_at: [0.4, 0.3, 0.85]}
    - {t: 9.0, position: [0.1, -0.5, 1.55], look_at: [0.2, 0.3, 0.85]}
    - {t: 12.0, position: [0.0, -0.55, 1.55], look_at: [0.0, 0.3, 0.85]}
  events:
    - {t: 2.0, action: place, object: milk}
    - {t: 4.0, action: move, object: cup, at: [0.3, 0.3], yaw_deg: 90}
    - {t: 7.0, action: pick, object: spoon, lift_m: 0.25}
    - {t: 8.0, action: remove, object: spoon}
    - {t: 10.0, action: remove, object: juice}
)yaml";

constexpr char kChemistryLabYaml[] =
    R"yaml(# A chemistry-lab bench (the paper's pipetting scenario): bottles with caps, a tube rack with
# tubes, a pipette tip box and a pipette. World frame: z up, metres; the bench front faces -y.
name: chemistry-lab
seed: 11
camera: {position: [0.0, -0.5, 1.5], look_at: [0.0, 0.3, 0.9]}
room: {floor: grey, wall: white, back_wall_y: 0.66}
supports:
  - id: bench
    kind: table
    color: grey
    center: [0.0, 0.3]
    size: [1.6, 0.7]
    height: 0.9
    drawers: {count: 4, color: white, handle_color: black}
objects:
  - {id: bottle_blue, class: Bottle, kind: bottle, color: white, cap: blue, diameter: 0.07,
     height: 0.2, at: [-0.4, 0.45]}
  - {id: bottle_red, class: Bottle, kind: bottle, color: brown, cap: red, diameter: 0.08,
     height: 0.22, at: [-0.28, 0.5]}
  - {id: rack, class: TubeRack, kind: box, color: yellow, size: [0.22, 0.06, 0.05],
     at: [0.05, 0.4]}
  - {id: tube, class: Tube, kind: cylinder, color: cyan, diameter: 0.016, height: 0.1,
     at: [-0.03, 0.4], on: rack, facings: {count: 5, step: [0.04, 0.0]}}
  - {id: tips, class: PipetteTipBox, kind: box, color: blue, size: [0.12, 0.08, 0.06],
     at: [0.35, 0.35], yaw_deg: 8}
  - {id: pipette, class: Pipette, kind: flat, color: white, size: [0.2, 0.025, 0.02],
     at: [0.1, 0.2], yaw_deg: 15}
  - {id: trash, class: TrashBox, kind: box, color: red, size: [0.1, 0.1, 0.12],
     at: [0.55, 0.5]}
)yaml";

constexpr char kSupermarketShelfYaml[] =
    R"yaml(# A supermarket shelf: four shelf floors with products in facings, grey product separators between
# the facings, and price tags with barcodes as thin strips on the floors' front edges. Each facing
# holds `rows` products one behind the other, pushed to the back (shoppers take from the front).
# World frame: z up, metres; the shelf faces -y.
name: supermarket-shelf
seed: 13
camera: {position: [0.0, -1.1, 1.1], look_at: [0.0, 0.3, 0.75]}
room: {floor: grey, wall: white}
supports:
  - id: shelf
    kind: shelf
    color: white
    center: [0.0, 0.3]
    size: [1.2, 0.4]
    floors: [0.1, 0.5, 0.9, 1.3]
    price_tags: white
    tag_spacing: 0.3
    separators: grey
objects:
  - {id: detergent, class: DetergentBottle, kind: bottle, color: orange, cap: white,
     diameter: 0.09, height: 0.28, at: [-0.48, 0.25], on: shelf/0,
     facings: {count: 7, step: [0.16, 0.0], rows: [3, 1, 4, 2, 2, 3, 1]}}
  - {id: cereal, class: CerealBox, kind: box, color: green, size: [0.19, 0.07, 0.28],
     at: [-0.45, 0.25], on: shelf/1, facings: {count: 5, step: [0.22, 0.0], rows: [4, 2, 5, 1, 3]}}
  - {id: can, class: Can, kind: cylinder, color: red, diameter: 0.066, height: 0.12,
     at: [-0.52, 0.22], on: shelf/2, facings: {count: 8, step: [0.075, 0.0], rows: [5, 3, 1, 4, 2, 5, 3, 2]}}
  - {id: tea, class: TeaBox, kind: box, color: magenta, size: [0.13, 0.07, 0.08],
     at: [0.19, 0.22], on: shelf/2, facings: {count: 3, step: [0.15, 0.0], rows: [2, 4, 1]}}
  - {id: pasta, class: PastaBox, kind: box, color: yellow, size: [0.12, 0.06, 0.2],
     at: [-0.4, 0.25], on: shelf/3, facings: {count: 6, step: [0.15, 0.0], rows: [6, 2, 4, 1, 3, 5]}}
)yaml";

const std::map<std::string, std::string_view, std::less<>>& Scenes() {
  static const std::map<std::string, std::string_view, std::less<>> scenes{
      {"breakfast", kBreakfastYaml},
      {"chemistry-lab", kChemistryLabYaml},
      {"supermarket-shelf", kSupermarketShelfYaml},
  };
  return scenes;
}

}  // namespace

const std::vector<std::string>& BuiltinSceneNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [name, yaml] : Scenes()) out.push_back(name);
    return out;
  }();
  return names;
}

Result<std::string_view> BuiltinSceneYaml(std::string_view name) {
  auto it = Scenes().find(name);
  if (it == Scenes().end()) {
    std::string known;
    for (const std::string& n : BuiltinSceneNames()) known += (known.empty() ? "" : ", ") + n;
    return NotFound("no built-in scene '" + std::string(name) + "' (known: " + known + ")");
  }
  return it->second;
}

Result<Scene> LoadBuiltinScene(std::string_view name) {
  SHERLOCK_ASSIGN_OR_RETURN(std::string_view yaml, BuiltinSceneYaml(name));
  return ParseSceneYaml(std::string(yaml), "builtin:" + std::string(name));
}

}  // namespace sherlock
