#!/usr/bin/env bash
# `gda retrain --shard i/N --partial-out DIR` then `--merge DIR` writes the
# snapshot the one-machine run writes (same content id), whatever the number
# of shards; a merge refuses a missing shard and partials of another run.
set -euo pipefail
gda="$1"
study="$(cd "$(dirname "$0")/../../fixtures/study" && pwd)"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$gda" import-study "$study/icra2019/fold0/train" "$study/icra2019/init" "$study/v2/fold2/train" --phase t \
  --data-dir "$tmp/d" >/dev/null 2>&1
# A saved base: --base seed trains the Initial agent's parser in every process, with a
# wall-clock bound per parse, so on a loaded machine the shards' bases could differ.
"$gda" snapshot seed --out "$tmp/initial" >/dev/null 2>&1
run=(--data-dir "$tmp/d" --from t --base "$tmp/initial" --epochs 2 --validation-share 0 --search-max-millis 0)
# Runs gda quietly; on failure shows what it said.
quiet() { "$@" >"$tmp/out" 2>"$tmp/log" || { echo "failed: ${*:2}"; tail -n 5 "$tmp/log"; exit 1; }; }
id_of() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['id'])" "$1/manifest.json"; }
quiet "$gda" retrain "${run[@]}" --out "$tmp/one" --json
want=$(id_of "$tmp/one")
for n in 3; do
  pids=()
  for ((i = 0; i < n; i++)); do
    "$gda" retrain "${run[@]}" --shard "$i/$n" --partial-out "$tmp/p$n" --json >/dev/null 2>"$tmp/shard$i.log" &
    pids+=($!)
  done
  for ((i = 0; i < n; i++)); do wait "${pids[$i]}" || { echo "shard $i/$n failed"; tail -n 5 "$tmp/shard$i.log"; exit 1; }; done
  quiet "$gda" retrain "${run[@]}" --merge "$tmp/p$n" --out "$tmp/m$n" --json
  got=$(id_of "$tmp/m$n")
  [ "$got" = "$want" ] || { echo "$n shards merged into $got, the one-machine run wrote $want"; exit 1; }
done
grep -q '"merged_shards": 3' "$tmp/m3/manifest.json" || { echo "the manifest does not say it was merged"; exit 1; }
ls "$tmp/p3" | grep -q partial- && { echo "a temporary partial was left"; exit 1; }
# A missing shard, another run's partials, bad shard numbers: clear errors, no snapshot.
mkdir "$tmp/q" && cp "$tmp/p3/shard-0-of-3.json" "$tmp/q/"
if "$gda" retrain "${run[@]}" --merge "$tmp/q" --out "$tmp/x1" 2>"$tmp/err"; then echo "merged without shards 1, 2"; exit 1; fi
grep -q "shard(s) 1, 2 of 3 are missing" "$tmp/err" || { echo "unclear error: $(cat "$tmp/err")"; exit 1; }
if "$gda" retrain "${run[@]}" --seed 7 --merge "$tmp/p3" --out "$tmp/x2" 2>"$tmp/err"; then echo "merged another run's shards"; exit 1; fi
grep -q "searched for other inputs" "$tmp/err" || { echo "unclear error: $(cat "$tmp/err")"; exit 1; }
if "$gda" retrain "${run[@]}" --shard 3/3 --partial-out "$tmp/q" 2>"$tmp/err"; then echo "shard 3/3 accepted"; exit 1; fi
grep -q "0 <= I < N" "$tmp/err" || { echo "unclear error: $(cat "$tmp/err")"; exit 1; }
[ ! -e "$tmp/x1" ] && [ ! -e "$tmp/x2" ] || { echo "a refused merge left a snapshot"; exit 1; }
echo ok
