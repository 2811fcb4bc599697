#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (libraries instrumented too, address
# and undefined-behaviour sanitizers) in build-fuzz/ and runs each for MINUTES
# on its committed seed corpus (fuzz/corpus/<name>; new inputs go to
# build-fuzz/corpus/<name>, crashes to build-fuzz/crashes/<name>/).
# usage: scripts/fuzz.sh MINUTES [NAME...]   (names: lexicon_reader parser study_log dialog_messages)
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=${1:?usage: scripts/fuzz.sh MINUTES [NAME...]}
shift
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(lexicon_reader parser study_log dialog_messages)
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DGDA_FUZZ=ON -DGDA_BUILD_TESTS=OFF -DGDA_BUILD_BENCH=OFF >/dev/null
targets=()
for n in "${names[@]}"; do targets+=("gda_${n}_fuzzer"); done
cmake --build build-fuzz --target "${targets[@]}"
status=0
for n in "${names[@]}"; do
  mkdir -p "build-fuzz/corpus/$n" "build-fuzz/crashes/$n"
  echo "== $n: ${minutes} min" >&2
  if ! "build-fuzz/fuzz/gda_${n}_fuzzer" -max_total_time=$((minutes * 60)) -timeout=10 -rss_limit_mb=4096 \
      -artifact_prefix="build-fuzz/crashes/$n/" -print_final_stats=1 "build-fuzz/corpus/$n" "fuzz/corpus/$n" \
      2> "build-fuzz/$n.log"; then
    echo "$n: FAILED, see build-fuzz/$n.log and build-fuzz/crashes/$n/" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "build-fuzz/$n.log" | sed "s/^/$n: /" >&2
  fi
done
exit $status
