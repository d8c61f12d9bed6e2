#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace sherlock {

/// A field value in the generic view of an annotation (for matching, printing and the wire).
using FieldValue =
    std::variant<double, std::string, std::vector<double>, std::map<std::string, double>>;
using FieldList = std::vector<std::pair<std::string, FieldValue>>;

/// Base of every annotation a hypothesis carries. Annotations are immutable once added to a Cas
/// and shared between copies of it (std::shared_ptr<const Annotation>).
/// Each concrete type is a struct deriving from AnnotationOf<Self> with a `kTypeName` that the
/// type system, the knowledge base and the query language all use.
class Annotation {
 public:
  virtual ~Annotation() = default;
  virtual std::string_view type_name() const = 0;
  /// The annotation's fields by name, in a fixed order.
  virtual FieldList Fields() const = 0;

  std::string source;       // the annotator that made it
  double confidence = 1.0;  // in [0, 1]
};

template <typename Self>
class AnnotationOf : public Annotation {
 public:
  std::string_view type_name() const final { return Self::kTypeName; }
};

}  // namespace sherlock
