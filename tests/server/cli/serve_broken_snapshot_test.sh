#!/usr/bin/env bash
# `gda serve` loads every open phase's agents at start: a stored snapshot whose
# files no longer match its manifest stops the start with what is wrong and
# where (phase, condition, file), instead of failing the first worker sent to
# it; with that phase closed the service starts.
set -euo pipefail
gda="$1"
tmp=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill $pid 2>/dev/null; rm -rf "$tmp"' EXIT
"$gda" snapshot seed --out "$tmp/s1" >/dev/null 2>&1
"$gda" phase create p1 --shape paper --split test --condition trained="$tmp/s1" --data-dir "$tmp/d" >/dev/null
"$gda" phase open p1 --data-dir "$tmp/d" >/dev/null
id=$(python3 -c "import json;print(json.load(open('$tmp/s1/manifest.json'))['id'])")
# serve SECONDS: starts the service; "listening" or its exit status.
serve() {
  "$gda" serve --port 0 --data-dir "$tmp/d" >"$tmp/log" 2>&1 &
  pid=$!
  for _ in $(seq 100); do
    grep -q "listening on" "$tmp/log" && { kill -TERM $pid; wait $pid || true; pid=; echo listening; return; }
    kill -0 $pid 2>/dev/null || { wait $pid && rc=0 || rc=$?; pid=; echo "exit $rc"; return; }
    sleep 0.1
  done
  echo "neither"
}
[ "$(serve)" = listening ] || { echo "a sound snapshot did not start:"; cat "$tmp/log"; exit 1; }
# One byte of the stored concept models changed (still valid JSON).
snap="$tmp/d/snapshots/$id"
chmod -R u+w "$snap"
sed -i '0,/"version"/s/"version"/ "version"/' "$snap/concepts.json"
[ "$(serve)" = "exit 1" ] || { echo "a changed snapshot was served:"; cat "$tmp/log"; exit 1; }
grep -q "phase p1, condition trained: agent snapshot $id cannot be loaded: .*do not match the manifest" "$tmp/log" ||
  { echo "unclear error:"; cat "$tmp/log"; exit 1; }
grep -q "gda phase close p1" "$tmp/log" || { echo "no way out named:"; cat "$tmp/log"; exit 1; }
"$gda" phase close p1 --data-dir "$tmp/d" >/dev/null
[ "$(serve)" = listening ] || { echo "did not start with the phase closed:"; cat "$tmp/log"; exit 1; }
echo ok
