#include "kb/planning/count_region.h"

#include <string>
#include <vector>

#include "engine/query/keywords.h"
#include "engine/query/units.h"

namespace sherlock::kb {

Result<std::optional<CountRegion>> CountRegionOf(const query::Description& d) {
  const query::Attribute* pose = d.Find("pose");
  const query::Attribute* width = d.Find("width");
  if (pose == nullptr && width == nullptr) return std::optional<CountRegion>();
  if (pose == nullptr || width == nullptr) {
    return InvalidArgument("count: a region needs both (pose (x y z)) and (width w)");
  }
  const auto* list = std::get_if<query::List>(&pose->value.node);
  std::vector<double> xyz;
  if (list != nullptr) {
    for (const auto& v : list->items) {
      const auto* n = std::get_if<query::Number>(&v.node);
      if (n == nullptr) continue;
      // The position is a length (metres when bare); the quaternion's four numbers carry no unit.
      const bool position = xyz.size() < 3;
      const query::Dimension dimension = query::DimensionOf(*n);
      if (dimension != query::Dimension::kNone &&
          (!position || dimension != query::Dimension::kLength)) {
        return InvalidArgument("count: " + std::string(position ? "a position" : "a quaternion") +
                               " number of (pose ...) cannot be in " + n->unit +
                               (position ? ": give a length, e.g. (pose (0.2 0.5 1.1)) in metres "
                                           "or (pose (20cm 50cm 110cm))"
                                         : ": qx qy qz qw are plain numbers"));
      }
      xyz.push_back(query::InBaseUnit(*n));
    }
  }
  // The paper's form also gives the facing's orientation (x y z qx qy qz qw); the counting
  // expert takes the facing's axes from the shelf front it sees, so only the position is read.
  if (list == nullptr || (xyz.size() != 3 && xyz.size() != 7) || xyz.size() != list->items.size()) {
    return InvalidArgument(
        "count: (pose ...) must be a list of numbers, (pose (x y z)) or (pose (x y z qx qy qz "
        "qw)) in metres");
  }
  const auto* w = std::get_if<query::Number>(&width->value.node);
  if (w != nullptr && query::DimensionOf(*w) != query::Dimension::kNone &&
      query::DimensionOf(*w) != query::Dimension::kLength) {
    return InvalidArgument("count: (width w) is a length; " + w->unit +
                           " is not one, e.g. (width 30 cm)");
  }
  if (w == nullptr || !(query::InBaseUnit(*w) > 0)) {
    return InvalidArgument("count: (width w) must be a positive length, e.g. (width 30 cm)");
  }
  return std::optional<CountRegion>(CountRegion{xyz[0], xyz[1], xyz[2], query::InBaseUnit(*w)});
}

query::Description WithoutTaskAttributes(const query::Description& target) {
  query::Description out = target;
  std::erase_if(out.attributes, [](const query::Attribute& a) {
    return a.name == "id" || a.name == "pose" || a.name == "width";
  });
  return out;
}

std::string ClassNamed(const query::Description& d) {
  if (!query::IsGenericType(d.type)) return d.type;
  for (const char* name : {"type", "class"}) {
    if (const query::Attribute* a = d.Find(name)) return query::WordOf(a->value);
  }
  return "";
}

}  // namespace sherlock::kb
