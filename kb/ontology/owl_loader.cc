#include "kb/ontology/owl_loader.h"

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <set>

#include "kb/ontology/owl_interpreter.h"
#include "kb/ontology/rdf_reader.h"
#include "kb/ontology/vocabulary.h"

namespace sherlock::kb {
namespace {

namespace fs = std::filesystem;

std::string Canonical(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

// The local file an import IRI stands for, or empty.
std::string ResolveImport(const std::string& import_iri, const std::string& importing_file,
                          const OwlLoadOptions& options) {
  if (auto it = options.import_files.find(import_iri); it != options.import_files.end()) {
    return it->second;
  }
  std::string name = import_iri;
  while (!name.empty() && (name.back() == '#' || name.back() == '/')) name.pop_back();
  if (const size_t cut = name.find_last_of('/'); cut != std::string::npos) {
    name = name.substr(cut + 1);
  }
  if (name.empty()) return {};
  std::vector<fs::path> dirs{fs::path(importing_file).parent_path()};
  for (const auto& d : options.search_dirs) dirs.emplace_back(d);
  const fs::path stem = fs::path(name).stem();
  for (const auto& dir : dirs) {
    for (const fs::path& candidate :
         {dir / name, dir / (name + ".owl"), dir / (name + ".ttl"), dir / (name + ".rdf"),
          dir / (stem.string() + ".owl"), dir / (stem.string() + ".ttl")}) {
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec)) return candidate.string();
    }
  }
  return {};
}

}  // namespace

Result<Ontology> LoadOntology(const std::vector<std::string>& paths,
                              const OwlLoadOptions& options) {
  std::vector<RdfDocument> documents;
  std::vector<std::string> warnings;
  std::set<std::string> loaded;
  std::deque<std::string> pending(paths.begin(), paths.end());
  while (!pending.empty()) {
    const std::string path = pending.front();
    pending.pop_front();
    if (!loaded.insert(Canonical(path)).second) continue;
    SHERLOCK_ASSIGN_OR_RETURN(RdfDocument document,
                              ReadRdfFile(path, static_cast<int>(documents.size())));
    for (const RdfTriple& t : document.triples) {
      if (t.predicate != iri::kOwlImports || !t.object.is_iri()) continue;
      const std::string file = ResolveImport(t.object.value, path, options);
      if (file.empty()) {
        warnings.push_back(path + ": owl:imports <" + t.object.value +
                           "> has no local file; skipped");
      } else {
        pending.push_back(file);
      }
    }
    documents.push_back(std::move(document));
  }
  for (const auto& [name, text] : options.generated_turtle) {
    SHERLOCK_ASSIGN_OR_RETURN(RdfDocument document,
                              ReadTurtleString(text, name, static_cast<int>(documents.size())));
    documents.push_back(std::move(document));
  }
  Ontology ontology;
  InterpretOwl(documents, ontology);
  for (auto& w : warnings) ontology.AddWarning(std::move(w));
  ontology.Finalize();
  return ontology;
}

Result<std::vector<std::string>> OntologyFilesIn(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return NotFound(dir + ": no such ontology folder");
  std::vector<std::string> paths;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".owl" || ext == ".ttl")) {
      paths.push_back(entry.path().string());
    }
  }
  std::sort(paths.begin(), paths.end());
  if (paths.empty()) return NotFound(dir + ": no .owl or .ttl files");
  return paths;
}

Result<Ontology> LoadOntologyDir(const std::string& dir, const OwlLoadOptions& options) {
  SHERLOCK_ASSIGN_OR_RETURN(std::vector<std::string> paths, OntologyFilesIn(dir));
  return LoadOntology(paths, options);
}

std::string ProjectOntologyDir() {
  if (const char* dir = std::getenv("SHERLOCK_KB_DIR"); dir != nullptr && *dir != 0) return dir;
  return SHERLOCK_KB_ONTOLOGY_DIR;
}

}  // namespace sherlock::kb
