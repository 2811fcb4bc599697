add_library(gda_dialog STATIC active_learning.cc agent_config.cc dialog_agent.cc agent_model.cc belief_state.cc command_eval.cc dialog_io.cc policy.cc question.cc roles.cc understanding.cc new_words.cc task_dialog.cc task_dialog_learning.cc task_dialog_state.cc)
target_link_libraries(gda_dialog PUBLIC gda_parser gda_grounding gda_perception gda_world nlohmann_json::nlohmann_json)
