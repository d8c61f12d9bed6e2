#include "kb/ontology/rdf_reader.h"

#include <raptor2.h>

#include <filesystem>
#include <memory>

namespace sherlock::kb {
namespace {

struct ParseState {
  RdfDocument* document;
  std::string blank_prefix;
  raptor_parser* parser = nullptr;
  std::string first_error;  // "<line>:<column>: message" of the first error raptor logged
};

std::string UriString(raptor_uri* uri) {
  return uri == nullptr ? std::string() : reinterpret_cast<const char*>(raptor_uri_as_string(uri));
}

RdfTerm ToTerm(const raptor_term* term, const std::string& blank_prefix) {
  RdfTerm out;
  switch (term->type) {
    case RAPTOR_TERM_TYPE_URI:
      out.kind = RdfTerm::Kind::kIri;
      out.value = UriString(term->value.uri);
      break;
    case RAPTOR_TERM_TYPE_BLANK:
      out.kind = RdfTerm::Kind::kBlank;
      out.value = blank_prefix + reinterpret_cast<const char*>(term->value.blank.string);
      break;
    case RAPTOR_TERM_TYPE_LITERAL:
    default:
      out.kind = RdfTerm::Kind::kLiteral;
      out.value.assign(reinterpret_cast<const char*>(term->value.literal.string),
                       term->value.literal.string_len);
      out.datatype = UriString(term->value.literal.datatype);
      break;
  }
  return out;
}

void OnStatement(void* user_data, raptor_statement* statement) {
  auto* state = static_cast<ParseState*>(user_data);
  if (statement->predicate->type != RAPTOR_TERM_TYPE_URI) return;
  state->document->triples.push_back({ToTerm(statement->subject, state->blank_prefix),
                                      UriString(statement->predicate->value.uri),
                                      ToTerm(statement->object, state->blank_prefix)});
}

void OnNamespace(void* user_data, raptor_namespace* ns) {
  auto* state = static_cast<ParseState*>(user_data);
  const unsigned char* prefix = raptor_namespace_get_prefix(ns);
  state->document->prefixes[prefix == nullptr ? "" : reinterpret_cast<const char*>(prefix)] =
      UriString(raptor_namespace_get_uri(ns));
}

void OnLog(void* user_data, raptor_log_message* message) {
  auto* state = static_cast<ParseState*>(user_data);
  if (message->level < RAPTOR_LOG_LEVEL_ERROR || !state->first_error.empty()) return;
  // The Turtle parser logs without a locator; the parser's own one knows the line then.
  const raptor_locator* locator = message->locator;
  if ((locator == nullptr || locator->line < 0) && state->parser != nullptr) {
    locator = raptor_parser_get_locator(state->parser);
  }
  std::string where;
  if (locator != nullptr && locator->line >= 0) {
    where = std::to_string(locator->line);
    if (locator->column >= 0) where += ":" + std::to_string(locator->column);
  }
  where += ": ";
  state->first_error = where + (message->text == nullptr ? "parse error" : message->text);
}

const char* SyntaxFor(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".ttl" || ext == ".n3") return "turtle";
  if (ext == ".owl" || ext == ".rdf" || ext == ".xml") return "rdfxml";
  return "guess";
}

struct WorldDeleter {
  void operator()(raptor_world* w) const { raptor_free_world(w); }
};
struct ParserDeleter {
  void operator()(raptor_parser* p) const { raptor_free_parser(p); }
};
struct UriDeleter {
  void operator()(raptor_uri* u) const { raptor_free_uri(u); }
};

// Parses `path` (when `text` is null) or `*text` with the named raptor syntax.
Result<RdfDocument> Parse(const std::string& path, const std::string* text, const char* syntax,
                          int file_number) {
  RdfDocument document;
  document.path = path;
  ParseState state{&document, "f" + std::to_string(file_number) + "_", nullptr, {}};

  std::unique_ptr<raptor_world, WorldDeleter> world(raptor_new_world());
  if (world == nullptr || raptor_world_open(world.get()) != 0) {
    return Internal(path + ": cannot start the RDF parser (raptor2)");
  }
  raptor_world_set_log_handler(world.get(), &state, OnLog);
  std::unique_ptr<raptor_parser, ParserDeleter> parser(raptor_new_parser(world.get(), syntax));
  if (parser == nullptr) return Internal(path + ": raptor2 has no parser for this syntax");
  state.parser = parser.get();
  raptor_parser_set_statement_handler(parser.get(), &state, OnStatement);
  raptor_parser_set_namespace_handler(parser.get(), &state, OnNamespace);

  int rc = 0;
  if (text == nullptr) {
    const std::string absolute = std::filesystem::absolute(path).string();
    unsigned char* uri_string = raptor_uri_filename_to_uri_string(absolute.c_str());
    std::unique_ptr<raptor_uri, UriDeleter> uri(raptor_new_uri(world.get(), uri_string));
    raptor_free_memory(uri_string);
    rc = raptor_parser_parse_file(parser.get(), uri.get(), uri.get());
  } else {
    const std::string base = "file:///generated/" + path;
    std::unique_ptr<raptor_uri, UriDeleter> uri(
        raptor_new_uri(world.get(), reinterpret_cast<const unsigned char*>(base.c_str())));
    rc = raptor_parser_parse_start(parser.get(), uri.get());
    if (rc == 0) {
      rc = raptor_parser_parse_chunk(
          parser.get(), reinterpret_cast<const unsigned char*>(text->data()), text->size(), 1);
    }
  }
  if (rc != 0 || !state.first_error.empty()) {
    return InvalidArgument(
        path + ":" +
        (state.first_error.empty() ? std::string(" cannot be parsed") : state.first_error));
  }
  return document;
}

}  // namespace

Result<RdfDocument> ReadRdfFile(const std::string& path, int file_number) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return NotFound(path + ": no such ontology file");
  }
  return Parse(path, nullptr, SyntaxFor(path), file_number);
}

Result<RdfDocument> ReadTurtleString(const std::string& text, const std::string& name,
                                     int file_number) {
  return Parse(name, &text, "turtle", file_number);
}

}  // namespace sherlock::kb
