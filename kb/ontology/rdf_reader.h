#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/base/result.h"

namespace sherlock::kb {

/// One RDF term. IRIs are absolute; blank nodes carry an id unique across every file a reader
/// has read (prefixed with the file's number); literals keep their lexical form and datatype IRI.
struct RdfTerm {
  enum class Kind { kIri, kBlank, kLiteral };
  Kind kind = Kind::kIri;
  std::string value;     // IRI, blank-node id or lexical form
  std::string datatype;  // literals only; empty for plain strings
  bool is_iri() const { return kind == Kind::kIri; }
  bool is_blank() const { return kind == Kind::kBlank; }
  bool is_literal() const { return kind == Kind::kLiteral; }
};

struct RdfTriple {
  RdfTerm subject;
  std::string predicate;  // always an IRI
  RdfTerm object;
};

/// What one file gave: its triples and the namespace prefixes it declared.
struct RdfDocument {
  std::string path;
  std::vector<RdfTriple> triples;
  std::map<std::string, std::string> prefixes;  // prefix -> namespace IRI
};

/// Parses RDF/XML or Turtle through libraptor2; the syntax is chosen from the extension
/// (.ttl/.n3 Turtle, .owl/.rdf/.xml RDF/XML) and guessed from the content otherwise.
/// A malformed file is kInvalidArgument "<path>:<line>:<column>: <parser message>"; a missing one
/// kNotFound. `file_number` makes blank-node ids unique across files.
/// Thread-safety: each call uses its own raptor world; safe to call concurrently.
Result<RdfDocument> ReadRdfFile(const std::string& path, int file_number);

/// Parses Turtle held in memory (a generated ontology); `name` stands for the file in messages
/// and is the document's path.
Result<RdfDocument> ReadTurtleString(const std::string& text, const std::string& name,
                                     int file_number);

}  // namespace sherlock::kb
