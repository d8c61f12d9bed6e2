#include "kb/planning/count_region.h"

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
      if (const auto* n = std::get_if<query::Number>(&v.node)) xyz.push_back(query::InBaseUnit(*n));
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
