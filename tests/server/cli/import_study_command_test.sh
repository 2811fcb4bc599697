#!/usr/bin/env bash
# `gda import-study` on the real fixture sessions: the counts line, a second
# run that adds nothing, a broken file reported as path:line and skipped.
set -euo pipefail
gda="$1"
study="$(cd "$(dirname "$0")/../../fixtures/study" && pwd)"
data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT
out=$("$gda" import-study "$study/icra2019/fold0/train" "$study/v2/fold2/train" --phase t --data-dir "$data" 2>/dev/null)
grep -q '"sessions":4' <<<"$out" || { echo "expected 4 sessions: $out"; exit 1; }
grep -q '"already_imported":0' <<<"$out" || { echo "a fresh store had imports: $out"; exit 1; }
out=$("$gda" import-study "$study/icra2019/fold0/train" "$study/v2/fold2/train" --phase t --data-dir "$data" 2>/dev/null)
grep -q '"sessions":0,' <<<"$out" && grep -q '"turns":0,' <<<"$out" && grep -q '"already_imported":4' <<<"$out" ||
  { echo "a second import added rows: $out"; exit 1; }
err=$("$gda" import-study "$study/broken/fold0/train" --phase b --data-dir "$data" 2>&1 >/dev/null)
grep -qE 'skipped .*/logs/5a347408316cd\.log:60: bad action' <<<"$err" || { echo "no path:line for the broken log: $err"; exit 1; }
if "$gda" import-study "$study/icra2019/fold0/train" --data-dir "$data" >/dev/null 2>&1; then
  echo "--phase was not required"; exit 1
fi
echo "ok"
