add_library(gda_world STATIC annotations.cc csv_reader.cc objects.cc office.cc tasks.cc world.cc world_lexicon.cc)
target_link_libraries(gda_world PUBLIC gda_util Eigen3::Eigen nlohmann_json::nlohmann_json)
