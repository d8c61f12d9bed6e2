#pragma once

#include <concepts>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"
#include "engine/base/result.h"

namespace sherlock {

/// What Registry::Register<T>() requires of an annotator class.
template <typename T>
concept AnnotatorClass = std::derived_from<T, Annotator> && requires(const ParameterMap& params) {
  { T::Descriptor() } -> std::same_as<const AnnotatorDescriptor&>;
  {T(params)};
};

/// Every known annotator by name, with its descriptor and a checked factory.
/// Thread-safety: register at start-up; afterwards const methods are safe from any thread.
class Registry {
 public:
  template <AnnotatorClass T>
  void Register() {
    Add(T::Descriptor(),
        [](const ParameterMap& p) -> std::unique_ptr<Annotator> { return std::make_unique<T>(p); });
  }

  /// Descriptors of every registered annotator, by name, without constructing any.
  std::vector<const AnnotatorDescriptor*> Descriptors() const;
  const AnnotatorDescriptor* Find(const std::string& name) const;

  /// Checks `params` against the descriptor: unknown names and values of the wrong type are
  /// errors naming the annotator and the parameter; missing ones take their defaults.
  Result<ParameterMap> ResolveParameters(const std::string& name,
                                         const std::map<std::string, ParameterValue>& params) const;

  /// Builds annotator `name` with `params`; unknown names or parameters are errors.
  Result<std::unique_ptr<Annotator>> Build(
      const std::string& name, const std::map<std::string, ParameterValue>& params = {}) const;

 private:
  using Factory = std::function<std::unique_ptr<Annotator>(const ParameterMap&)>;
  void Add(const AnnotatorDescriptor& descriptor, Factory factory);

  struct Entry {
    const AnnotatorDescriptor* descriptor;
    Factory factory;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace sherlock
