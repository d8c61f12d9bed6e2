#include "engine/scene/scene_yaml.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/scene/color_words.h"

namespace sherlock {
namespace {

// Parsing throws this inside the module only; ParseSceneYaml turns it into a Status.
struct SceneError {
  std::string message;
};

[[noreturn]] void Fail(const std::string& where, const std::string& what) {
  throw SceneError{where + ": " + what};
}

double Number(const YAML::Node& node, const std::string& key, const std::string& where,
              std::optional<double> fallback = std::nullopt) {
  const YAML::Node v = node[key];
  if (!v) {
    if (fallback) return *fallback;
    Fail(where, "missing key '" + key + "'");
  }
  try {
    const double d = v.as<double>();
    if (!std::isfinite(d)) Fail(where, "'" + key + "' is not finite");
    return d;
  } catch (const YAML::Exception&) {
    Fail(where, "'" + key + "' is not a number");
  }
}

std::string Text(const YAML::Node& node, const std::string& key, const std::string& where,
                 std::optional<std::string> fallback = std::nullopt) {
  const YAML::Node v = node[key];
  if (!v) {
    if (fallback) return *fallback;
    Fail(where, "missing key '" + key + "'");
  }
  if (!v.IsScalar()) Fail(where, "'" + key + "' must be a string");
  return v.as<std::string>();
}

Eigen::VectorXd Vector(const YAML::Node& node, const std::string& key, const std::string& where,
                       int n) {
  const YAML::Node v = node[key];
  if (!v) Fail(where, "missing key '" + key + "'");
  if (!v.IsSequence() || static_cast<int>(v.size()) != n) {
    Fail(where, "'" + key + "' must be a list of " + std::to_string(n) + " numbers");
  }
  Eigen::VectorXd out(n);
  for (int i = 0; i < n; ++i) {
    try {
      out[i] = v[i].as<double>();
    } catch (const YAML::Exception&) {
      Fail(where, "'" + key + "' must be a list of " + std::to_string(n) + " numbers");
    }
  }
  return out;
}

Rgb8 Color(const YAML::Node& node, const std::string& key, const std::string& where,
           std::optional<std::string> fallback = std::nullopt) {
  const std::string word = Text(node, key, where, fallback);
  Result<Rgb8> rgb = ColorOfWord(word);
  if (!rgb.ok()) Fail(where, "'" + key + "': " + rgb.status().message());
  return *rgb;
}

Eigen::Isometry3d Pose(double x, double y, double z, double yaw_deg) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// A shelf floor's extent front to back (world y; the shelf faces -y) and its separators' colour
// (empty: none).
struct ShelfFloorInfo {
  double front_y = 0, back_y = 0;
  std::string separator_color;
};

constexpr double kSeparatorHeight = 0.05;

class Builder {
 public:
  explicit Builder(std::string origin) : origin_(std::move(origin)) {}

  Scene Build(const YAML::Node& root) {
    if (!root.IsMap()) Fail(origin_, "a scene description must be a map");
    scene_.name = Text(root, "name", origin_);
    scene_.seed = static_cast<uint64_t>(Number(root, "seed", origin_, 1.0));
    if (const YAML::Node cam = root["camera"]) {
      const std::string where = origin_ + ": camera";
      scene_.camera_position_W = Vector(cam, "position", where, 3);
      scene_.camera_look_at_W = Vector(cam, "look_at", where, 3);
      if (const YAML::Node k = cam["intrinsics"]) ParseIntrinsics(k, where + ".intrinsics");
    }
    AddRoom(root["room"] ? root["room"] : YAML::Node(YAML::NodeType::Map));
    const YAML::Node supports = root["supports"];
    if (supports && !supports.IsSequence()) Fail(origin_, "'supports' must be a list");
    for (size_t i = 0; supports && i < supports.size(); ++i) AddSupport(supports[i], i);
    const YAML::Node objects = root["objects"];
    if (objects && !objects.IsSequence()) Fail(origin_, "'objects' must be a list");
    for (size_t i = 0; objects && i < objects.size(); ++i) AddObject(objects[i], i);
    if (const YAML::Node episode = root["episode"]) {
      ParseEpisode(episode);
    } else {
      scene_.episode = LookAroundEpisode(scene_.camera_position_W, scene_.camera_look_at_W);
    }
    return scene_;
  }

 private:
  void ParseIntrinsics(const YAML::Node& k, const std::string& where) {
    Intrinsics& in = scene_.intrinsics;
    in.width = static_cast<int>(Number(k, "width", where, in.width));
    in.height = static_cast<int>(Number(k, "height", where, in.height));
    in.fx = Number(k, "fx", where, in.fx);
    in.fy = Number(k, "fy", where, in.fy);
    in.cx = Number(k, "cx", where, (in.width - 1) / 2.0);
    in.cy = Number(k, "cy", where, (in.height - 1) / 2.0);
    if (in.width <= 0 || in.height <= 0 || in.width > 8192 || in.height > 8192 || in.fx <= 0 ||
        in.fy <= 0) {
      Fail(where, "the image size must be in 1..8192 and the focal lengths positive");
    }
  }

  void AddFurniture(const std::string& class_name, const std::string& color_word,
                    const Eigen::Vector3d& center_W, const Eigen::Vector3d& extent_m, bool labelled,
                    Texture texture = Texture::kSolid) {
    SceneFurniture f;
    f.class_name = class_name;
    f.color_word = color_word;
    f.albedo = *ColorOfWord(color_word);
    f.X_WF.translation() = center_W;
    f.extent_m = extent_m;
    f.texture = texture;
    f.label = labelled ? static_cast<uint16_t>(kFurnitureLabelBase + furniture_labels_++) : 0;
    scene_.furniture.push_back(f);
  }

  void AddRoom(const YAML::Node& room) {
    const std::string where = origin_ + ": room";
    const std::string floor = Text(room, "floor", where, "grey");
    const std::string wall = Text(room, "wall", where, "white");
    Color(room, "floor", where, "grey");
    Color(room, "wall", where, "white");
    AddFurniture("Floor", floor, {0, 0, -0.025}, {12, 12, 0.05}, false);
    // The back wall: far behind by default; a kitchen counter stands against it.
    const double back_y = Number(room, "back_wall_y", where, 3.0);
    AddFurniture("Wall", wall, {0, back_y + 0.025, 1.5}, {12, 0.05, 3}, false);
    AddFurniture("Wall", wall, {-3.5, 0, 1.5}, {0.05, 12, 3}, false);
    AddFurniture("Wall", wall, {3.5, 0, 1.5}, {0.05, 12, 3}, false);
  }

  void AddSupport(const YAML::Node& s, size_t index) {
    std::string where = origin_ + ": supports[" + std::to_string(index) + "]";
    const std::string id = Text(s, "id", where);
    where += " (" + id + ")";
    const std::string kind = Text(s, "kind", where);
    const std::string color = Text(s, "color", where, "white");
    Color(s, "color", where, "white");
    const Eigen::Vector2d c = Vector(s, "center", where, 2);
    const Eigen::Vector2d size = Vector(s, "size", where, 2);
    if (size.minCoeff() <= 0) Fail(where, "'size' must be positive");
    if (kind == "table") {
      const double height = Number(s, "height", where, 0.75);
      AddFurniture("Table", color, {c.x(), c.y(), height - 0.02}, {size.x(), size.y(), 0.04}, true);
      AddSurface(id, height);
      if (const YAML::Node d = s["drawers"]) AddDrawers(d, where + ".drawers", c, size, height);
    } else if (kind == "shelf") {
      AddShelf(s, where, id, color, c, size);
    } else {
      Fail(where, "unknown kind '" + kind + "' (known: table, shelf)");
    }
  }

  // A cabinet under the table top, its front (-y) face split into drawer fronts with handles.
  void AddDrawers(const YAML::Node& d, const std::string& where, const Eigen::Vector2d& c,
                  const Eigen::Vector2d& size, double height) {
    const int count = static_cast<int>(Number(d, "count", where, 3));
    if (count < 1 || count > 20) Fail(where, "'count' must be in 1..20");
    const std::string color = Text(d, "color", where, "white");
    const std::string handle_color = Text(d, "handle_color", where, "grey");
    Color(d, "color", where, "white");
    Color(d, "handle_color", where, "grey");
    const double cabinet_h = height - 0.04;
    const double front_y = c.y() - size.y() / 2 + 0.04;
    AddFurniture("Cabinet", color, {c.x(), c.y() + 0.02, cabinet_h / 2},
                 {size.x() - 0.02, size.y() - 0.04, cabinet_h}, false);
    const double drawer_w = size.x() / count;
    const double drawer_h = std::min(0.2, cabinet_h);
    for (int k = 0; k < count; ++k) {
      const double x = c.x() - size.x() / 2 + (k + 0.5) * drawer_w;
      const double z = cabinet_h - drawer_h / 2 - 0.01;
      AddFurniture("DrawerFront", color, {x, front_y - 0.01, z}, {drawer_w - 0.01, 0.02, drawer_h},
                   true);
      AddFurniture("Handle", handle_color, {x, front_y - 0.035, z + drawer_h * 0.2},
                   {std::min(0.12, drawer_w * 0.5), 0.02, 0.018}, true);
    }
  }

  void AddShelf(const YAML::Node& s, const std::string& where, const std::string& id,
                const std::string& color, const Eigen::Vector2d& c, const Eigen::Vector2d& size) {
    const YAML::Node floors = s["floors"];
    if (!floors || !floors.IsSequence() || floors.size() == 0) {
      Fail(where, "'floors' must be a list of heights in metres");
    }
    const double top = floors[floors.size() - 1].as<double>() + 0.4;
    AddFurniture("ShelfBack", color, {c.x(), c.y() + size.y() / 2, top / 2}, {size.x(), 0.02, top},
                 false);
    for (double side : {-1.0, 1.0}) {
      AddFurniture("ShelfSide", color, {c.x() + side * size.x() / 2, c.y(), top / 2},
                   {0.02, size.y(), top}, false);
    }
    const std::string tag_color = Text(s, "price_tags", where, "");
    if (!tag_color.empty()) Color(s, "price_tags", where);
    const double tag_spacing = Number(s, "tag_spacing", where, 0.3);
    const std::string separator_color = Text(s, "separators", where, "");
    if (!separator_color.empty()) Color(s, "separators", where);
    for (size_t k = 0; k < floors.size(); ++k) {
      double z = 0;
      try {
        z = floors[k].as<double>();
      } catch (const YAML::Exception&) {
        Fail(where, "floors[" + std::to_string(k) + "] is not a number");
      }
      AddFurniture("ShelfFloor", color, {c.x(), c.y(), z - 0.01}, {size.x(), size.y(), 0.02}, true);
      AddSurface(id + "/" + std::to_string(k), z);
      // The floor's inner depth: from its front edge to the back panel's front face.
      shelf_floors_[id + "/" + std::to_string(k)] = {c.y() - size.y() / 2,
                                                     c.y() + size.y() / 2 - 0.01, separator_color};
      if (tag_color.empty()) continue;
      // Price tags: thin strips with barcodes hanging from each floor's front edge.
      for (double x = c.x() - size.x() / 2 + tag_spacing / 2; x < c.x() + size.x() / 2;
           x += tag_spacing) {
        AddFurniture("PriceTag", tag_color, {x, c.y() - size.y() / 2 - 0.004, z - 0.02},
                     {0.06, 0.006, 0.03}, true, Texture::kBarcode);
      }
    }
  }

  ObjectKind Kind(const std::string& kind, const std::string& where) {
    static const std::map<std::string, ObjectKind> kinds{
        {"box", ObjectKind::kBox},       {"cylinder", ObjectKind::kCylinder},
        {"bottle", ObjectKind::kBottle}, {"cup", ObjectKind::kCup},
        {"bowl", ObjectKind::kBowl},     {"plate", ObjectKind::kPlate},
        {"flat", ObjectKind::kFlat},     {"glass", ObjectKind::kGlass}};
    auto it = kinds.find(kind);
    if (it == kinds.end()) {
      Fail(where, "unknown kind '" + kind +
                      "' (known: box, cylinder, bottle, cup, bowl, plate, flat, glass)");
    }
    return it->second;
  }

  void AddObject(const YAML::Node& n, size_t index) {
    std::string where = origin_ + ": objects[" + std::to_string(index) + "]";
    if (!n.IsMap()) Fail(where, "an object must be a map");
    SceneObject o;
    o.id = Text(n, "id", where);
    where += " (" + o.id + ")";
    o.class_name = Text(n, "class", where);
    o.kind = Kind(Text(n, "kind", where), where);
    o.color_word = Text(n, "color", where);
    o.albedo = Color(n, "color", where);
    if (o.kind == ObjectKind::kBox || o.kind == ObjectKind::kFlat) {
      o.extent_m = Vector(n, "size", where, 3);
    } else {
      const double diameter = Number(n, "diameter", where);
      o.extent_m = {diameter, diameter, Number(n, "height", where)};
    }
    if (o.extent_m.minCoeff() <= 0) Fail(where, "sizes must be positive");
    if (o.kind == ObjectKind::kBottle) o.cap_albedo = Color(n, "cap", where, "white");
    o.shape = Text(n, "shape", where, ShapeOf(o.kind));
    o.size_class = Text(n, "size_class", where, SizeClassOf(o.extent_m.maxCoeff()));
    o.shiny = n["shiny"] && n["shiny"].as<std::string>() == "true";
    o.present = !(n["present"] && n["present"].as<std::string>() == "false");
    const Eigen::Vector2d at = Vector(n, "at", where, 2);
    const double yaw = Number(n, "yaw_deg", where, 0.0);
    const std::string on = Text(n, "on", where, first_surface_);
    double base_z = 0;
    if (on.empty()) {
      base_z = 0;  // the floor
    } else if (auto s = surfaces_.find(on); s != surfaces_.end()) {
      base_z = s->second;
    } else if (SceneObject* below = scene_.FindObject(on)) {
      base_z = below->X_WO.translation().z() + below->extent_m.z() / 2;
      if (below->kind == ObjectKind::kPlate || below->kind == ObjectKind::kBox) {
        // on top of it
      } else {
        base_z -= below->extent_m.z() * 0.8;  // inside an open object (a tube in its rack)
      }
    } else {
      Fail(where, "'on: " + on + "' names no support surface or earlier object");
    }
    int count = 1;
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    std::vector<int> rows;  // products one behind the other in each facing; empty: one
    if (const YAML::Node f = n["facings"]) {
      count = static_cast<int>(Number(f, "count", where + ".facings"));
      step = Vector(f, "step", where + ".facings", 2);
      if (count < 1 || count > 100) Fail(where + ".facings", "'count' must be in 1..100");
      if (f["rows"]) rows = Rows(f["rows"], count, where + ".facings");
    }
    const auto floor = shelf_floors_.find(on);
    if (!rows.empty() && floor == shelf_floors_.end()) {
      Fail(where + ".facings", "'rows' needs the object on a shelf floor (on: shelf/k)");
    }
    for (int k = 0; k < count; ++k) {
      const Eigen::Vector2d xy = at + k * step;
      const int depth = rows.empty() ? 1 : rows[k];
      for (int j = 0; j < depth; ++j) {
        SceneObject copy = o;
        if (count > 1) copy.id = o.id + "#" + std::to_string(k);
        if (j > 0) copy.id += "/" + std::to_string(j);
        // With rows the facing is filled from the back panel forwards (shoppers take from the
        // front); copy j = 0 is the front one.
        const double y =
            rows.empty() ? xy.y() : floor->second.back_y - (depth - j - 0.5) * o.extent_m.y();
        copy.X_WO = Pose(xy.x(), y, base_z + o.extent_m.z() / 2, yaw);
        copy.label = static_cast<uint16_t>(scene_.objects.size() + 1);
        if (copy.label >= kFurnitureLabelBase) Fail(where, "too many objects (at most 999)");
        scene_.objects.push_back(copy);
      }
    }
    if (floor != shelf_floors_.end() && !floor->second.separator_color.empty() && count > 1) {
      AddSeparators(o, floor->second, at, step, count, base_z, where);
    }
  }

  std::vector<int> Rows(const YAML::Node& r, int count, const std::string& where) {
    if (!r.IsSequence() || static_cast<int>(r.size()) != count) {
      Fail(where, "'rows' must be a list of `count` (" + std::to_string(count) + ") numbers");
    }
    std::vector<int> rows;
    for (size_t k = 0; k < r.size(); ++k) {
      int v = -1;
      try {
        v = r[k].as<int>();
      } catch (const YAML::Exception&) {
      }
      if (v < 0 || v > 50) Fail(where, "rows[" + std::to_string(k) + "] must be in 0..50");
      rows.push_back(v);
    }
    return rows;
  }

  // Product separators: thin plates from the floor's front edge to its back between neighbouring
  // facings and at both ends of the run, as wide as the gap allows (at most 1 cm).
  void AddSeparators(const SceneObject& o, const ShelfFloorInfo& floor, const Eigen::Vector2d& at,
                     const Eigen::Vector2d& step, int count, double base_z,
                     const std::string& where) {
    const double gap = std::abs(step.x()) - o.extent_m.x();
    if (gap <= 0.004) Fail(where, "separators need a gap of more than 4 mm between the facings");
    const double width = std::min(0.01, 0.6 * gap);
    const double depth = floor.back_y - floor.front_y;
    for (int k = 0; k <= count; ++k) {
      const double x = at.x() + (k - 0.5) * step.x();
      AddFurniture("Separator", floor.separator_color,
                   {x, (floor.front_y + floor.back_y) / 2, base_z + kSeparatorHeight / 2},
                   {width, depth, kSeparatorHeight}, true);
    }
  }

  void ParseEpisode(const YAML::Node& e) {
    const std::string where = origin_ + ": episode";
    Episode& ep = scene_.episode;
    ep.rate_hz = Number(e, "rate_hz", where, 10.0);
    ep.duration_s = Number(e, "duration_s", where, 10.0);
    ep.exposure_s = Number(e, "exposure_s", where, 0.03);
    if (ep.rate_hz <= 0 || ep.rate_hz > 1000) Fail(where, "'rate_hz' must be in (0, 1000]");
    if (ep.duration_s <= 0) Fail(where, "'duration_s' must be positive");
    const YAML::Node traj = e["trajectory"];
    if (!traj || !traj.IsSequence() || traj.size() == 0) {
      Fail(where, "'trajectory' must be a list of {t, position, look_at} keyframes");
    }
    for (size_t i = 0; i < traj.size(); ++i) {
      const std::string w = where + ".trajectory[" + std::to_string(i) + "]";
      CameraKeyframe k{Number(traj[i], "t", w), Vector(traj[i], "position", w, 3),
                       Vector(traj[i], "look_at", w, 3)};
      if (!ep.trajectory.empty() && k.t_s < ep.trajectory.back().t_s) {
        Fail(w, "keyframes must be in time order");
      }
      ep.trajectory.push_back(k);
    }
    const YAML::Node events = e["events"];
    for (size_t i = 0; events && i < events.size(); ++i) {
      const std::string w = where + ".events[" + std::to_string(i) + "]";
      SceneEvent ev;
      ev.t_s = Number(events[i], "t", w);
      const std::string action = Text(events[i], "action", w);
      static const std::map<std::string, SceneEventAction> actions{
          {"place", SceneEventAction::kPlace},
          {"remove", SceneEventAction::kRemove},
          {"move", SceneEventAction::kMove},
          {"pick", SceneEventAction::kPick}};
      auto a = actions.find(action);
      if (a == actions.end())
        Fail(w, "unknown action '" + action + "' (known: place, remove, move, pick)");
      ev.action = a->second;
      ev.object_id = Text(events[i], "object", w);
      if (scene_.FindObject(ev.object_id) == nullptr) {
        Fail(w, "'object: " + ev.object_id + "' names no object");
      }
      if (events[i]["at"]) {
        ev.has_position = true;
        ev.position_W = Vector(events[i], "at", w, 2);
      }
      if (events[i]["yaw_deg"]) {
        ev.has_yaw = true;
        ev.yaw_deg = Number(events[i], "yaw_deg", w);
      }
      ev.lift_m = Number(events[i], "lift_m", w, 0.25);
      ep.events.push_back(ev);
    }
    std::stable_sort(ep.events.begin(), ep.events.end(),
                     [](const SceneEvent& a, const SceneEvent& b) { return a.t_s < b.t_s; });
  }

  void AddSurface(const std::string& name, double z) {
    if (first_surface_.empty()) first_surface_ = name;
    surfaces_[name] = z;
  }

  std::string origin_;
  Scene scene_;
  std::string first_surface_;               // where objects without `on:` stand
  std::map<std::string, double> surfaces_;  // support surface name -> its height (world z)
  std::map<std::string, ShelfFloorInfo> shelf_floors_;  // "shelf/k" -> its depth, separators
  int furniture_labels_ = 0;
};

}  // namespace

Result<Scene> ParseSceneYaml(const std::string& yaml_text, const std::string& origin) {
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    return Builder(origin).Build(root);
  } catch (const SceneError& e) {
    return InvalidArgument(e.message);
  } catch (const YAML::Exception& e) {
    return InvalidArgument(origin + ": " + e.what());
  }
}

Result<Scene> LoadSceneFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return NotFound("scene description '" + path + "' not found");
  std::stringstream text;
  text << in.rdbuf();
  return ParseSceneYaml(text.str(), path);
}

}  // namespace sherlock
