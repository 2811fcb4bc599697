# gda_bridge_bench: the bridge's transcript-to-speech latency against a real gda serve.
add_executable(gda_bridge_bench bridge_latency_bench.cc)
target_link_libraries(gda_bridge_bench PRIVATE gda_bridge_ws)
