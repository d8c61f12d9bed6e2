#pragma once

#include <string>
#include <string_view>

namespace sherlock::kb {

/// How an attribute of the query language is perceived.
struct AttributeBinding {
  enum class Kind {
    kPerceived,  // an annotation type answers it: color -> SemanticColor
    kClass,      // type / class: expands through the ontology
    kRelation,   // location, part-of, contains: answered from other objects and the map
  };
  Kind kind = Kind::kPerceived;
  std::string annotation_type;  // for kPerceived, and what kRelation needs perceived (or empty)
};

/// The binding of `attribute`; nullptr when Sherlock has no way to perceive it. The table: color
/// SemanticColor, shape Shape, size SemanticSize, pose Pose, width/height/depth/volume
/// Geometry, capacity ModelFit, opening Opening, location Location (relation), logo Logo, text
/// Text, obj-part Detection, cad-model CadModel, grasp-points GraspPoints, type/class (class),
/// part-of and contains (relations on Geometry), category Location.
const AttributeBinding* FindAttributeBinding(std::string_view attribute);

}  // namespace sherlock::kb
