# perception_bench: prints the leave-objects-out CV estimate of concept-model
# quality on annotations.csv and the online add-one-label + retrain latency.
add_executable(perception_bench perception_bench.cc)
target_link_libraries(perception_bench PRIVATE gda_perception)
# selection_bench: every candidate of the nested selection, the nested estimate
# and its optimism, under 3-fold, 16/8-split and leave-one-object-out protocols.
add_executable(perception_selection_bench selection_bench.cc)
target_link_libraries(perception_selection_bench PRIVATE gda_perception)
