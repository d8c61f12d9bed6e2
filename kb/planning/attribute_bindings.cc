#include "kb/planning/attribute_bindings.h"

#include <map>

namespace sherlock::kb {

const AttributeBinding* FindAttributeBinding(std::string_view attribute) {
  using K = AttributeBinding::Kind;
  static const std::map<std::string, AttributeBinding, std::less<>> kBindings = {
      {"color", {K::kPerceived, "SemanticColor"}},
      {"shape", {K::kPerceived, "Shape"}},
      {"size", {K::kPerceived, "SemanticSize"}},
      {"pose", {K::kPerceived, "Pose"}},
      {"width", {K::kPerceived, "Geometry"}},
      {"height", {K::kPerceived, "Geometry"}},
      {"depth", {K::kPerceived, "Geometry"}},
      {"volume", {K::kPerceived, "Geometry"}},
      // A container's capacity is the volume of its fitted cylinder (expert_knowledge.ttl).
      {"capacity", {K::kPerceived, "ModelFit"}},
      {"opening", {K::kPerceived, "Opening"}},
      {"logo", {K::kPerceived, "Logo"}},
      {"text", {K::kPerceived, "Text"}},
      {"obj-part", {K::kPerceived, "Detection"}},
      {"cad-model", {K::kPerceived, "CadModel"}},
      {"grasp-points", {K::kPerceived, "GraspPoints"}},
      {"type", {K::kClass, ""}},
      {"class", {K::kClass, ""}},
      {"location", {K::kRelation, "Location"}},
      {"category", {K::kRelation, "Location"}},
      {"part-of", {K::kRelation, "Geometry"}},
      {"contains", {K::kRelation, "Geometry"}},
  };
  const auto it = kBindings.find(attribute);
  return it == kBindings.end() ? nullptr : &it->second;
}

}  // namespace sherlock::kb
