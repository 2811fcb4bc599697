# Plain programs that print the parser's figures (see README section in
# parser_bench.cc), and the tool that builds the WordNet word vectors.
add_executable(gda_parser_bench parser_bench.cc synthetic_pairs.cc)
target_link_libraries(gda_parser_bench PRIVATE gda_parser)
add_executable(gda_build_word_vectors build_word_vectors.cc)
target_link_libraries(gda_build_word_vectors PRIVATE gda_parser)
add_executable(gda_similarity_bench similarity_bench.cc)
target_link_libraries(gda_similarity_bench PRIVATE gda_parser)
