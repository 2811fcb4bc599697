add_library(gda_store STATIC database.cc migrations.cc)
target_link_libraries(gda_store PUBLIC gda_util SQLite::SQLite3)
