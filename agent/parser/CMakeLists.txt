add_library(gda_parser STATIC
  category.cc
  cky_parser.cc
  features.cc
  lexicon.cc
  lexicon_inducer.cc
  parse_cache.cc
  parse_result.cc
  parser_model.cc
  perceptron_trainer.cc
  similarity_index.cc
  tokenizer.cc
  training_pairs.cc
  weights.cc
  word_vectors.cc
  wordnet_vectors.cc)
target_link_libraries(gda_parser PUBLIC gda_semantics gda_util PRIVATE Eigen3::Eigen)
