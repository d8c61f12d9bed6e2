# sherlock::query: the query language (lexer, parser, printer, attribute registry).
# Standard C++ only: the CLI links it, so no PCL, OpenCV, Eigen, yaml or DDS here.
sherlock_library(query SOURCES
  ast.cc
  attribute_registry.cc
  description_parser.cc
  keywords.cc
  lexer.cc
  parser.cc
  printer.cc
  syntax_error.cc
  token.cc
  token_cursor.cc
  units.cc)
target_compile_features(sherlock_query PUBLIC cxx_std_20)
target_link_libraries(sherlock_query PUBLIC sherlock::base)
