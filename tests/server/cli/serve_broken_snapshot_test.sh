#!/usr/bin/env bash
# A broken snapshot is refused where the operator is, never served to a worker:
# `gda phase create` refuses a folder that does not load and a snapshot id
# that is not installed (a typo); `gda serve` loads every open phase's agents at
# start, and a stored snapshot whose files no longer match its manifest stops
# the start with what is wrong and where (phase, condition, file); with that
# phase closed the service starts, its admin API will not open the phase (409,
# saying why) until the snapshot is put right, and then does.
set -euo pipefail
gda="$1"
tmp=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill $pid 2>/dev/null; rm -rf "$tmp"' EXIT
"$gda" snapshot seed --out "$tmp/s1" >/dev/null 2>&1
# A typo for an id, and a folder with a file changed since it was written.
if "$gda" phase create p0 --condition trained=s1-typo --data-dir "$tmp/d" 2>"$tmp/err"; then
  echo "a snapshot id that is not installed was admitted"; exit 1
fi
grep -q "'s1-typo' is not a snapshot folder, nor a snapshot id installed under" "$tmp/err" ||
  { echo "unclear refusal: $(cat "$tmp/err")"; exit 1; }
cp -r "$tmp/s1" "$tmp/changed"
echo " " >>"$tmp/changed/config.json"
if "$gda" phase create p0 --condition trained="$tmp/changed" --data-dir "$tmp/d" 2>"$tmp/err"; then
  echo "a changed snapshot folder was admitted"; exit 1
fi
grep -q "changed: cannot be served: .*do not match the manifest's content id" "$tmp/err" ||
  { echo "unclear refusal: $(cat "$tmp/err")"; exit 1; }
[ "$("$gda" phase list --data-dir "$tmp/d" | grep -c '^p0')" = 0 ] || { echo "a refused phase was recorded"; exit 1; }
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
# Running, the admin API will not open it (409, saying why); put right, it opens.
"$gda" serve --port 0 --data-dir "$tmp/d" --admin-token tok >"$tmp/log" 2>&1 &
pid=$!
for _ in $(seq 100); do grep -q "listening on" "$tmp/log" && break; sleep 0.1; done
port=$(grep -o '127.0.0.1:[0-9]*' "$tmp/log" | head -1 | cut -d: -f2)
open_p1() {
  curl -s -o "$tmp/body" -w '%{http_code}' -H 'Authorization: Bearer tok' -d '{"name":"p1"}' \
    "http://127.0.0.1:$port/admin/api/phases/open"
}
[ "$(open_p1)" = 409 ] || { echo "a phase whose agent cannot load was opened: $(cat "$tmp/body")"; exit 1; }
grep -q "condition 'trained': agent snapshot $id cannot be served: .*do not match the manifest" "$tmp/body" ||
  { echo "unclear 409: $(cat "$tmp/body")"; exit 1; }
sed -i '0,/ "version"/s/ "version"/"version"/' "$snap/concepts.json"
[ "$(open_p1)" = 200 ] || { echo "the repaired phase did not open: $(cat "$tmp/body")"; exit 1; }
kill -TERM $pid; wait $pid || true; pid=
echo ok
