#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include "engine/base/result.h"

namespace sherlock {

class Cas;

/// What a field of an annotation type holds; for the knowledge base and for documentation.
struct FieldSpec {
  std::string name;
  std::string kind;  // "number", "string", "vector", "distribution"
  std::string unit;  // "m", "m^3", "" when unitless
  std::string doc;
};

struct AnnotationTypeSpec {
  std::string name;  // e.g. "SemanticColor"; the knowledge base knows the same name
  std::string doc;
  std::vector<FieldSpec> fields;
};

/// A view is a named sofa of the Cas: "rgb", "depth", "cloud", "normals", "planes", ...
/// A view with a `derive` function is made from the Cas on first use (the organized cloud).
struct ViewSpec {
  std::string name;
  std::string doc;
  bool provided_by_frame = false;  // present in every Cas (rgb, depth) or derivable from it
  std::function<std::shared_ptr<const void>(const Cas&)> derive;  // null unless derivable
  std::type_index derive_type = std::type_index(typeid(void));    // what derive returns
};

/// The registry of annotation and view types, with dense ids for the Cas's slots.
/// Thread-safety: registration and lookup are safe from any thread. A Cas sizes its slots when it
/// is made, so types are registered at start-up, before frames flow.
class TypeSystem {
 public:
  /// The process-wide type system, with the engine's built-in types registered.
  static TypeSystem& Global();

  /// Registers a type (idempotent for the same name); returns its id.
  int RegisterAnnotation(AnnotationTypeSpec spec);
  int RegisterView(ViewSpec spec);

  /// Id of a registered type, or nullopt.
  std::optional<int> AnnotationId(std::string_view name) const;
  std::optional<int> ViewId(std::string_view name) const;
  /// Id of a type that must exist (programmer error otherwise: aborts with the name).
  int RequireAnnotationId(std::string_view name) const;
  int RequireViewId(std::string_view name) const;

  AnnotationTypeSpec annotation(int id) const;
  ViewSpec view(int id) const;
  size_t annotation_count() const;
  size_t view_count() const;
  std::vector<std::string> AnnotationNames() const;
  std::vector<std::string> ViewNames() const;

 private:
  TypeSystem();
  mutable std::mutex mu_;
  std::vector<AnnotationTypeSpec> annotations_;
  std::vector<ViewSpec> views_;
};

/// Dense id of annotation type T (T::kTypeName), looked up once.
template <typename T>
int AnnotationTypeId() {
  static const int id = TypeSystem::Global().RequireAnnotationId(T::kTypeName);
  return id;
}

}  // namespace sherlock
