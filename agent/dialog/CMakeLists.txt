add_library(gda_dialog STATIC dialog_io.cc)
target_link_libraries(gda_dialog PUBLIC gda_world nlohmann_json::nlohmann_json)
