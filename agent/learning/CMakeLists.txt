# Learning from finished conversations: reading the original studies' logs,
# pair induction, the latent-parse search, validation by worker, retraining.
# One source per line; append.
add_library(gda_learning STATIC
  conversation.cc
  descriptions.cc
  latent_search.cc
  pair_induction.cc
  python_literal.cc
  retrainer.cc
  study_log.cc
  study_session.cc
  validation.cc
  word_concepts.cc
  word_kinds.cc
)
target_link_libraries(gda_learning PUBLIC gda_dialog gda_util nlohmann_json::nlohmann_json spdlog::spdlog Threads::Threads)
