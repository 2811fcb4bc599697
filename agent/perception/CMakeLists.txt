add_library(gda_perception STATIC concept_model.cc concept_store.cc concept_store_io.cc context_cache.cc context_classifier.cc evaluation.cc label_set.cc
            metrics.cc)
target_link_libraries(gda_perception PUBLIC gda_world Eigen3::Eigen OpenCVParts::OpenCVParts)
