# perception_bench: prints the leave-objects-out CV estimate of concept-model
# quality on annotations.csv and the online add-one-label + retrain latency.
add_executable(perception_bench perception_bench.cc)
target_link_libraries(perception_bench PRIVATE gda_perception)
