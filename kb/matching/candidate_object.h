#pragma once

#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sherlock::kb {

/// A value an expert annotated, with its confidence in [0, 1].
struct ScoredValue {
  std::string value;
  double confidence = 1.0;
};

/// What the matcher and the planner see of an object, whether it is a hypothesis of the current
/// Cas (candidate_from_cas.h) or an object of the belief state. A plain value type.
struct CandidateObject {
  std::string id;  // the #uid answers carry; hypotheses use "h<index>"
  /// The KB class it was recognised as (a class name the KnowledgeBase resolves), empty when
  /// unknown, with the recogniser's confidence.
  std::string class_name;
  double class_confidence = 1.0;
  /// Symbolic attributes in the query language's words: "color" -> {green 0.7, white 0.2},
  /// "shape" -> {box 0.9}, "size" -> {medium}. Best first.
  std::map<std::string, std::vector<ScoredValue>> symbols;
  /// Quantities in base units (m, m^3): "width", "height", "depth", "volume", "capacity".
  std::map<std::string, double> quantities;
  /// Pose of the object O in the world W, and its box size along its own axes (metres).
  std::optional<Eigen::Isometry3d> X_WO;
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();
  /// The semantic-map region it is on or in (Location), e.g. "counter_top" / "table-top".
  std::string region;
  std::string region_category;
  /// Ids of the objects this one is a part of, and of those it contains, when known.
  std::string part_of;
  std::vector<std::string> contains;

  /// The best annotated value for `attribute`, or nullptr.
  const ScoredValue* Best(const std::string& attribute) const {
    const auto it = symbols.find(attribute);
    return it == symbols.end() || it->second.empty() ? nullptr : &it->second.front();
  }
};

/// The objects currently believed to be in the world: the planner reads them for context (a
/// tube rack on the table restricts where tubes are looked for), the matcher matches against
/// them. The belief state implements this later; tests and helpers use VectorBelievedObjects.
/// Thread-safety: implementations say; Objects() is expected to return a snapshot.
class BelievedObjects {
 public:
  virtual ~BelievedObjects() = default;
  virtual std::vector<CandidateObject> Objects() const = 0;
};

/// A fixed list of objects.
class VectorBelievedObjects final : public BelievedObjects {
 public:
  explicit VectorBelievedObjects(std::vector<CandidateObject> objects)
      : objects_(std::move(objects)) {}
  std::vector<CandidateObject> Objects() const override { return objects_; }

 private:
  std::vector<CandidateObject> objects_;
};

}  // namespace sherlock::kb
