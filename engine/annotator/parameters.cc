#include "engine/annotator/parameters.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace sherlock {

std::string_view ParameterTypeName(ParameterType type) {
  switch (type) {
    case ParameterType::kBool:
      return "bool";
    case ParameterType::kInt:
      return "int";
    case ParameterType::kDouble:
      return "double";
    case ParameterType::kString:
      return "string";
  }
  return "?";
}

const ParameterValue& ParameterMap::At(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) {
    std::fprintf(stderr, "ParameterMap: '%s' was not declared by the annotator\n", name.c_str());
    std::abort();  // programmer error: the descriptor's defaults fill every declared name
  }
  return it->second;
}

bool ParameterMap::GetBool(const std::string& name) const { return std::get<bool>(At(name)); }
int64_t ParameterMap::GetInt(const std::string& name) const { return std::get<int64_t>(At(name)); }
double ParameterMap::GetDouble(const std::string& name) const {
  const ParameterValue& v = At(name);
  if (const auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
  return std::get<double>(v);
}
const std::string& ParameterMap::GetString(const std::string& name) const {
  return std::get<std::string>(At(name));
}

std::string ParameterValueToString(const ParameterValue& value) {
  std::ostringstream os;
  std::visit(
      [&os](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          os << (v ? "true" : "false");
        } else {
          os << v;
        }
      },
      value);
  return os.str();
}

}  // namespace sherlock
