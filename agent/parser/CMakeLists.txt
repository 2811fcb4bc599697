add_library(gda_parser STATIC
  category.cc
  cky_parser.cc
  features.cc
  lexicon.cc
  parse_result.cc
  similarity_index.cc
  tokenizer.cc
  weights.cc
  word_vectors.cc)
target_link_libraries(gda_parser PUBLIC gda_semantics gda_util)
