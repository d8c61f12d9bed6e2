#include "engine/annotator/registry.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sherlock {

void Registry::Add(const AnnotatorDescriptor& descriptor, Factory factory) {
  if (entries_.count(descriptor.name) != 0) {
    std::fprintf(stderr, "Registry: annotator '%s' registered twice\n", descriptor.name.c_str());
    std::abort();  // programmer error
  }
  entries_[descriptor.name] = {&descriptor, std::move(factory)};
}

std::vector<const AnnotatorDescriptor*> Registry::Descriptors() const {
  std::vector<const AnnotatorDescriptor*> out;
  for (const auto& [name, entry] : entries_) out.push_back(entry.descriptor);
  return out;
}

const AnnotatorDescriptor* Registry::Find(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? nullptr : it->second.descriptor;
}

namespace {

// Converts `value` to `type` where that loses nothing (an int where a double is asked); else error.
Result<ParameterValue> Coerce(const ParameterValue& value, ParameterType type,
                              const std::string& where) {
  switch (type) {
    case ParameterType::kBool:
      if (std::holds_alternative<bool>(value)) return value;
      break;
    case ParameterType::kInt:
      if (std::holds_alternative<int64_t>(value)) return value;
      break;
    case ParameterType::kDouble:
      if (const auto* i = std::get_if<int64_t>(&value))
        return ParameterValue(static_cast<double>(*i));
      if (const auto* d = std::get_if<double>(&value); d != nullptr && std::isfinite(*d)) {
        return value;
      }
      break;
    case ParameterType::kString:
      if (std::holds_alternative<std::string>(value)) return value;
      break;
  }
  return InvalidArgument(where + " must be of type " + std::string(ParameterTypeName(type)) +
                         ", got '" + ParameterValueToString(value) + "'");
}

}  // namespace

Result<ParameterMap> Registry::ResolveParameters(
    const std::string& name, const std::map<std::string, ParameterValue>& params) const {
  const AnnotatorDescriptor* d = Find(name);
  if (d == nullptr) return NotFound("unknown annotator '" + name + "'");
  ParameterMap resolved;
  for (const ParameterSpec& spec : d->parameters) resolved.Set(spec.name, spec.default_value);
  for (const auto& [key, value] : params) {
    const ParameterSpec* spec = nullptr;
    for (const ParameterSpec& s : d->parameters) {
      if (s.name == key) spec = &s;
    }
    if (spec == nullptr) {
      std::string known;
      for (const ParameterSpec& s : d->parameters) known += (known.empty() ? "" : ", ") + s.name;
      return InvalidArgument("annotator '" + name + "' has no parameter '" + key + "'" +
                             (known.empty() ? " (it takes none)" : " (it takes: " + known + ")"));
    }
    SHERLOCK_ASSIGN_OR_RETURN(
        ParameterValue v, Coerce(value, spec->type, "parameter '" + key + "' of '" + name + "'"));
    resolved.Set(key, std::move(v));
  }
  return resolved;
}

Result<std::unique_ptr<Annotator>> Registry::Build(
    const std::string& name, const std::map<std::string, ParameterValue>& params) const {
  SHERLOCK_ASSIGN_OR_RETURN(ParameterMap resolved, ResolveParameters(name, params));
  return entries_.at(name).factory(resolved);
}

}  // namespace sherlock
