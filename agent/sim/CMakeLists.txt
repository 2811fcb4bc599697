add_library(gda_sim STATIC simulated_worker.cc simulation.cc study_command.cc worker_model.cc)
target_link_libraries(gda_sim PUBLIC gda_dialog gda_world)
