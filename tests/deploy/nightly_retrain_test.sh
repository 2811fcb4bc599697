#!/usr/bin/env bash
# scripts/nightly-retrain end to end on a data dir with imported conversations:
# it backs up, retrains, promotes and logs one line; with nothing new it does
# nothing and says so; of two runs at once one retrains and the other stops;
# killed half-way it leaves no partial snapshot and the next run recovers.
set -euo pipefail
gda="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
nightly="$root/scripts/nightly-retrain"
study="$root/tests/fixtures/study"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
d="$tmp/d"
# A saved base keeps each run short (--base seed, the default, is what systemd_units_test runs).
"$gda" snapshot seed --out "$tmp/initial" >/dev/null 2>&1
run() { "$nightly" --data-dir "$d" --gda "$gda" --base "$tmp/initial" --epochs 1 "$@"; }
visible() { ls "$d/snapshots" | sort | tr '\n' ' '; }  # what a server or an operator sees
names() { printf '%s\n' "$@" | sort | tr '\n' ' '; }

if "$nightly" --data-dir "$tmp/none" --gda "$gda" 2>"$tmp/err"; then echo "ran without a database"; exit 1; fi
grep -q "no database to learn from" "$tmp/err" || { echo "unclear error: $(cat "$tmp/err")"; exit 1; }

"$gda" import-study "$study/icra2019/fold0/train" --phase a --data-dir "$d" >/dev/null 2>&1
out=$(run)
grep -qE "^nightly-retrain: promoted [0-9a-f]{64} from initial: new_dialogs=[1-9].* dialogs=[0-9]+ pairs=[0-9]+ .*backup=gda-" <<<"$out" \
  || { echo "unexpected log line: $out"; exit 1; }
first=$(readlink "$d/snapshots/current")
[ -f "$d/snapshots/$first/manifest.json" ] || { echo "current does not point at a snapshot"; exit 1; }
[ "$(ls "$d/backups" | wc -l)" = 1 ] || { echo "no backup was taken first"; exit 1; }
[ "$(visible)" = "$(names "$first" current)" ] || { echo "unexpected snapshots: $(visible)"; exit 1; }

# Nothing new: does nothing and says so.
out=$(run)
grep -q "nothing new: .* no retrain" <<<"$out" || { echo "unexpected: $out"; exit 1; }
[ "$(ls "$d/backups" | wc -l)" = 1 ] && [ "$(visible)" = "$(names "$first" current)" ] || { echo "a run with nothing new changed things"; exit 1; }

# The lock held (a run in progress): the second says so and changes nothing.
"$gda" import-study "$study/v2/fold2/train" --phase b --data-dir "$d" >/dev/null 2>&1
flock "$d/nightly-retrain.lock" sleep 3 &
sleep 0.5
out=$(run)
grep -q "another nightly-retrain holds" <<<"$out" || { echo "ran while the lock was held: $out"; exit 1; }
[ "$(visible)" = "$(names "$first" current)" ] || { echo "the locked-out run changed the snapshots"; exit 1; }
wait
# Two at once for real: exactly one retrains.
run >"$tmp/r1" & run >"$tmp/r2" & wait
cat "$tmp/r1" "$tmp/r2" >"$tmp/both"
[ "$(grep -c "promoted\|rejected" "$tmp/both")" = 1 ] && [ "$(grep -c "another nightly-retrain holds" "$tmp/both")" = 1 ] \
  || { echo "two runs at once: $(cat "$tmp/both")"; exit 1; }
second=$(readlink "$d/snapshots/current")

# Killed half-way through gda retrain: no partial snapshot is visible, current and the state are unchanged.
"$gda" import-study "$study/icra2019/init" --phase c --data-dir "$d" >/dev/null 2>&1
cp "$d/nightly-retrain.json" "$tmp/state-before"
before=$(visible)
# Several rounds: the kill lands after the first round is logged and well before the snapshot is saved.
setsid "$nightly" --data-dir "$d" --gda "$gda" --base "$tmp/initial" --epochs 4 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 200); do [ -s "$d/snapshots/.incoming/retrain.log" ] && break; sleep 0.05; done
[ -d "$d/snapshots/.incoming" ] || { echo "the run never reached gda retrain"; kill -9 -- -"$pid"; exit 1; }
kill -9 -- -"$pid"
wait "$pid" 2>/dev/null || true
[ "$(visible)" = "$before" ] || { echo "after a crash: $(visible), before: $before"; exit 1; }
[ "$(readlink "$d/snapshots/current")" = "$second" ] || { echo "current moved after a crash"; exit 1; }
cmp -s "$d/nightly-retrain.json" "$tmp/state-before" || { echo "the state changed after a crash"; exit 1; }
out=$(run)
grep -qE "promoted|rejected" <<<"$out" || { echo "the run after a crash: $out"; exit 1; }
[ ! -e "$d/snapshots/.incoming" ] || { echo "the crashed run's folder was left"; exit 1; }
echo ok
