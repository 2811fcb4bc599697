# The SQLite store: connection, migrations, the single writer, typed tables.
add_library(gda_store STATIC database.cc backup.cc migrations.cc store_writer.cc hit_tables.cc turn_record.cc phase_tables.cc
            wal_write_buffer.cc)
target_link_libraries(gda_store PUBLIC gda_util SQLite::SQLite3 nlohmann_json::nlohmann_json Threads::Threads)
# The tables the offline learning jobs read and write (conversations for
# retraining, study imports): they speak the agent's learning types.
add_library(gda_store_learning STATIC conversation_tables.cc research_tables.cc study_import.cc)
target_link_libraries(gda_store_learning PUBLIC gda_store gda_learning)
