// sherlock-plan (`sherlock plan '<query>'`): plans the pipeline a query needs, from the
// knowledge base and the annotator descriptors, and prints it with the reason each annotator is
// in it, without running anything.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "annotators/register.h"
#include "engine/query/parser.h"
#include "engine/query/printer.h"
#include "kb/knowledge_base.h"
#include "kb/planning/planner.h"
#include "server/common/paths.h"

int main(int argc, char** argv) {
  using namespace sherlock;
  CLI::App app{"Plan the pipeline a query needs and print it with the reason for each annotator"};
  app.name("sherlock plan");
  std::string text;
  std::string robot_name = "pr2";
  std::string continuous_name = "continuous";
  std::vector<std::string> extra_files;
  app.add_option("query", text, "the query, e.g. \"(detect (an object (shape round)))\"")
      ->required();
  app.add_option("--robot", robot_name, "robot name in config/robots, or a file")
      ->capture_default_str();
  app.add_option("--continuous", continuous_name,
                 "the pipeline to start from (config/pipelines name or file; 'empty' for none)")
      ->capture_default_str();
  app.add_option("--kb", extra_files, "extra ontology files (OWL RDF/XML or Turtle)");
  std::vector<std::string> objects;
  app.add_option("--object", objects,
                 "a believed object ID=Class[:shape] (repeatable), e.g. cup-1=Cup for "
                 "\"(inspect #cup-1 :grasp-points)\"");
  CLI11_PARSE(app, argc, argv);
  std::vector<kb::CandidateObject> believed;
  for (const std::string& o : objects) {
    const size_t eq = o.find('='), colon = o.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || eq == 0 || eq + 1 == o.size()) {
      std::fprintf(stderr, "sherlock plan: --object '%s': expected ID=Class[:shape]\n", o.c_str());
      return 2;
    }
    kb::CandidateObject c;
    c.id = o.substr(0, eq);
    c.class_name =
        o.substr(eq + 1, colon == std::string::npos ? std::string::npos : colon - eq - 1);
    if (colon != std::string::npos) c.symbols["shape"] = {{o.substr(colon + 1), 1.0}};
    believed.push_back(std::move(c));
  }
  const kb::VectorBelievedObjects beliefs(believed);

  auto query = query::Parse(text);
  if (!query.ok()) {
    std::fprintf(stderr, "sherlock plan: %s\n", query.status().message().c_str());
    return 2;
  }
  const std::string robot_path = robot_name.find('/') != std::string::npos
                                     ? robot_name
                                     : ConfigDir() + "/robots/" + robot_name + ".yaml";
  auto robot = LoadRobotDescription(robot_path);
  if (!robot.ok()) {
    std::fprintf(stderr, "sherlock plan: %s\n", robot.status().ToString().c_str());
    return 2;
  }
  PipelineSpec continuous{"empty", {}};
  if (continuous_name != "empty") {
    auto spec = LoadPipelineSpec(PipelinePath(continuous_name));
    if (!spec.ok()) {
      std::fprintf(stderr, "sherlock plan: %s\n", spec.status().ToString().c_str());
      return 2;
    }
    continuous = *spec;
  }
  auto kb = kb::KnowledgeBase::Load(&BuiltinRegistry(), extra_files);
  if (!kb.ok()) {
    std::fprintf(stderr, "sherlock plan: %s\n", kb.status().ToString().c_str());
    return 2;
  }
  for (const auto& warning : kb->ontology().warnings()) {
    std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
  const kb::Planner planner(BuiltinRegistry(), *kb, *robot);
  auto plan = planner.PlanQuery(*query, continuous, &beliefs);
  if (!plan.ok()) {
    std::fprintf(stderr, "sherlock plan: cannot plan: %s\n", plan.status().message().c_str());
    return 1;
  }
  std::printf("plan for %s\nrobot %s, starting from pipeline '%s':\n%s",
              query::Print(*query).c_str(), robot->name.c_str(), continuous.name.c_str(),
              plan->Format().c_str());
  return 0;
}
