add_library(gda_semantics STATIC
  type_table.cc
  ontology.cc
  term_pool.cc
  term_pool_reduce.cc
  term_reader.cc
  term_writer.cc
  term_matcher.cc)
target_link_libraries(gda_semantics PUBLIC gda_util)
