add_library(gda_grounding STATIC denotation.cc grounder.cc knowledge_base.cc)
target_link_libraries(gda_grounding PUBLIC gda_semantics gda_world)
