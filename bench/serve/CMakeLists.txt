# One dialog turn through HitService without the network, and the store's
# transaction of a turn alone (Google Benchmark).
if(benchmark_FOUND)
  add_executable(gda_bench_hit_turn hit_turn_bench.cc)
  target_link_libraries(gda_bench_hit_turn PRIVATE gda_hit benchmark::benchmark)
  add_executable(gda_bench_store_turn store_turn_bench.cc)
  target_link_libraries(gda_bench_store_turn PRIVATE gda_store benchmark::benchmark)
else()
  message(WARNING "gda_bench_hit_turn skipped: Google Benchmark not found (libbenchmark-dev)")
endif()
# The transport alone, for scripts/loadtest --echo 1 (no Google Benchmark needed).
add_executable(gda_ws_echo_serve ws_echo_serve.cc)
target_link_libraries(gda_ws_echo_serve PRIVATE gda_http)
