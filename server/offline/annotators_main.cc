// sherlock-annotators (`sherlock annotators`): lists every registered annotator with its
// descriptor, read without constructing any annotator.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "annotators/register.h"

namespace {

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "-" : s;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sherlock;
  CLI::App app{"List the registered annotators and their descriptors"};
  app.name("sherlock annotators");
  CLI11_PARSE(app, argc, argv);
  for (const AnnotatorDescriptor* d : BuiltinRegistry().Descriptors()) {
    std::printf("%s (%s, ~%.1f ms): %s\n", d->name.c_str(),
                std::string(AnnotatorKindName(d->kind)).c_str(), d->cost_ms, d->doc.c_str());
    std::vector<std::string> inputs = d->input_views;
    inputs.insert(inputs.end(), d->input_annotations.begin(), d->input_annotations.end());
    std::printf("  inputs: %s\n", Join(inputs).c_str());
    for (const auto& o : d->outputs) {
      std::printf("  output: %s%s%s\n", o.type.c_str(), o.is_view ? " (view)" : "",
                  o.domain.empty() ? "" : (" in {" + Join(o.domain) + "}").c_str());
    }
    std::printf("  capabilities: %s\n", Join(d->capabilities).c_str());
    for (const auto& p : d->parameters) {
      std::printf("  param %s: %s = %s  (%s)\n", p.name.c_str(),
                  std::string(ParameterTypeName(p.type)).c_str(),
                  ParameterValueToString(p.default_value).c_str(), p.doc.c_str());
    }
  }
  return 0;
}
