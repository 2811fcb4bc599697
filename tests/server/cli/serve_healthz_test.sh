#!/usr/bin/env bash
# `gda serve` starts on a free loopback port, reports its database, answers
# /healthz, serves the page and the maps, and stops cleanly on SIGTERM.
set -euo pipefail
gda="$1"
tmp=$(mktemp -d)
log="$tmp/serve.log"
"$gda" serve --port 0 --data-dir "$tmp/var" >"$log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true; rm -rf "$tmp"' EXIT
for _ in $(seq 50); do grep -q "listening on" "$log" && break; sleep 0.1; done
port=$(grep -o '127.0.0.1:[0-9]*' "$log" | head -1 | cut -d: -f2)
[ -n "$port" ] || { echo "no port in log:"; cat "$log"; exit 1; }
grep -q "database $tmp/var/gda.sqlite3" "$log" || { echo "database not reported:"; cat "$log"; exit 1; }
health=$(curl -sf "http://127.0.0.1:$port/healthz")
grep -q '"status":"ok"' <<<"$health" || { echo "bad healthz: $health"; exit 1; }
curl -sf "http://127.0.0.1:$port/" | grep -q "Robot dialog task" || { echo "page missing"; exit 1; }
[ "$(curl -s -o /dev/null -w '%{content_type}' "http://127.0.0.1:$port/maps/3510.png")" = "image/png" ]
[ "$(curl -s -o /dev/null -w '%{http_code}' --path-as-is "http://127.0.0.1:$port/../README.md")" = "404" ]
[ -f "$tmp/var/gda.sqlite3" ]
[ "$(sqlite3 "$tmp/var/gda.sqlite3" 'SELECT COUNT(*) FROM server_starts')" = "1" ]
kill -TERM $pid
wait $pid
echo "ok"
