# Learning from finished conversations: reading the original studies' logs
# (more to come: pair induction, retraining). One source per line; append.
add_library(gda_learning STATIC
  python_literal.cc
  study_log.cc
  study_session.cc
)
target_link_libraries(gda_learning PUBLIC gda_dialog gda_util nlohmann_json::nlohmann_json)
