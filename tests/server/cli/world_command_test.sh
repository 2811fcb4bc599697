#!/usr/bin/env bash
# `gda world` on the built-in world prints the expected counts; a broken world fails with file:line.
set -euo pipefail
gda="$1"
out=$("$gda" world)
for want in "rooms: 26  people: 9" "objects: 32" "contexts: 17" "look-fc7: 4096 dims" "predicates: 81"; do
  grep -qF "$want" <<<"$out" || { echo "missing '$want' in:"; echo "$out"; exit 1; }
done
json=$("$gda" world --json)
grep -q '"rooms": 26' <<<"$json" || { echo "bad JSON: $json"; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
src=$(cd "$(dirname "$0")/../../.." && pwd)
cp -r "$src/data" "$tmp/data"
chmod -R u+w "$tmp/data"
sed -i '12s/.*/lab 3414a/' "$tmp/data/office/static_facts.txt"
if err=$("$gda" world --world-dir "$tmp/data" 2>&1); then echo "broken world loaded"; exit 1; fi
grep -q "static_facts.txt:12: expected pred(arg, ...)" <<<"$err" || { echo "unclear error: $err"; exit 1; }
echo "ok"
