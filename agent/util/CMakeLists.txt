add_library(gda_util STATIC strings.cc)
target_link_libraries(gda_util PUBLIC spdlog::spdlog)
