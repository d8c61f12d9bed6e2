sherlock_test(query_test
  SOURCES
    attribute_registry_test.cc
    corpus_test.cc
    error_examples.cc
    errors_test.cc
    grammar_examples.cc
    grammar_test.cc
    lexer_test.cc
    limits_test.cc
    paper_examples.cc
    paper_queries_test.cc
    printer_test.cc
    units_test.cc
  LIBS sherlock::query)
