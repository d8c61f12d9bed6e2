#include "engine/cas/type_system.h"

#include <cstdio>
#include <cstdlib>

#include "engine/cas/builtin_types.h"

namespace sherlock {

TypeSystem& TypeSystem::Global() {
  static TypeSystem* const instance = new TypeSystem();  // never destroyed: used at exit too
  return *instance;
}

TypeSystem::TypeSystem() { RegisterBuiltinTypes(*this); }

int TypeSystem::RegisterAnnotation(AnnotationTypeSpec spec) {
  std::lock_guard lock(mu_);
  for (size_t i = 0; i < annotations_.size(); ++i) {
    if (annotations_[i].name == spec.name) return static_cast<int>(i);
  }
  annotations_.push_back(std::move(spec));
  return static_cast<int>(annotations_.size() - 1);
}

int TypeSystem::RegisterView(ViewSpec spec) {
  std::lock_guard lock(mu_);
  for (size_t i = 0; i < views_.size(); ++i) {
    if (views_[i].name == spec.name) return static_cast<int>(i);
  }
  views_.push_back(std::move(spec));
  return static_cast<int>(views_.size() - 1);
}

std::optional<int> TypeSystem::AnnotationId(std::string_view name) const {
  std::lock_guard lock(mu_);
  for (size_t i = 0; i < annotations_.size(); ++i) {
    if (annotations_[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> TypeSystem::ViewId(std::string_view name) const {
  std::lock_guard lock(mu_);
  for (size_t i = 0; i < views_.size(); ++i) {
    if (views_[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

namespace {
[[noreturn]] void DieUnknown(const char* what, std::string_view name) {
  std::fprintf(stderr, "TypeSystem: %s type '%.*s' is not registered\n", what,
               static_cast<int>(name.size()), name.data());
  std::abort();
}
}  // namespace

int TypeSystem::RequireAnnotationId(std::string_view name) const {
  if (auto id = AnnotationId(name)) return *id;
  DieUnknown("annotation", name);
}

int TypeSystem::RequireViewId(std::string_view name) const {
  if (auto id = ViewId(name)) return *id;
  DieUnknown("view", name);
}

AnnotationTypeSpec TypeSystem::annotation(int id) const {
  std::lock_guard lock(mu_);
  return annotations_.at(id);
}

ViewSpec TypeSystem::view(int id) const {
  std::lock_guard lock(mu_);
  return views_.at(id);
}

size_t TypeSystem::annotation_count() const {
  std::lock_guard lock(mu_);
  return annotations_.size();
}

size_t TypeSystem::view_count() const {
  std::lock_guard lock(mu_);
  return views_.size();
}

std::vector<std::string> TypeSystem::AnnotationNames() const {
  std::lock_guard lock(mu_);
  std::vector<std::string> names;
  for (const auto& a : annotations_) names.push_back(a.name);
  return names;
}

std::vector<std::string> TypeSystem::ViewNames() const {
  std::lock_guard lock(mu_);
  std::vector<std::string> names;
  for (const auto& v : views_) names.push_back(v.name);
  return names;
}

}  // namespace sherlock
