add_library(gda_dialog STATIC belief_state.cc dialog_io.cc roles.cc)
target_link_libraries(gda_dialog PUBLIC gda_world nlohmann_json::nlohmann_json)
