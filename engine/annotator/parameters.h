#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <variant>

#include "engine/base/result.h"

namespace sherlock {

/// A parameter value as written in a pipeline file.
using ParameterValue = std::variant<bool, int64_t, double, std::string>;

enum class ParameterType { kBool, kInt, kDouble, kString };
std::string_view ParameterTypeName(ParameterType type);

/// One parameter an annotator accepts, with its default and a one-line doc.
struct ParameterSpec {
  std::string name;
  ParameterType type = ParameterType::kDouble;
  ParameterValue default_value;
  std::string doc;
};

/// Parameters by name, already checked against a descriptor (every name known, every value of the
/// declared type, defaults filled in). Reading an undeclared name is a programmer error.
class ParameterMap {
 public:
  ParameterMap() = default;
  explicit ParameterMap(std::map<std::string, ParameterValue> values)
      : values_(std::move(values)) {}

  bool GetBool(const std::string& name) const;
  int64_t GetInt(const std::string& name) const;
  /// Accepts an int value as well.
  double GetDouble(const std::string& name) const;
  const std::string& GetString(const std::string& name) const;

  bool Has(const std::string& name) const { return values_.count(name) != 0; }
  void Set(const std::string& name, ParameterValue value) { values_[name] = std::move(value); }
  const std::map<std::string, ParameterValue>& values() const { return values_; }

 private:
  const ParameterValue& At(const std::string& name) const;
  std::map<std::string, ParameterValue> values_;
};

std::string ParameterValueToString(const ParameterValue& value);

}  // namespace sherlock
