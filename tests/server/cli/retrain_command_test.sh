#!/usr/bin/env bash
# `gda retrain` on imported real sessions writes an immutable snapshot whose
# manifest records its parent and validation; `gda phase create` admits it,
# and refuses one marked not promotable unless --force.
set -euo pipefail
gda="$1"
study="$(cd "$(dirname "$0")/../../fixtures/study" && pwd)"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$gda" import-study "$study/icra2019/fold0/train" "$study/v2/fold2/train" --phase t --data-dir "$tmp/d" >/dev/null 2>&1
out=$("$gda" retrain --data-dir "$tmp/d" --from t --base seed --out "$tmp/s1" --epochs 2 --validation-share 0 --json 2>/dev/null)
python3 - "$tmp/s1/manifest.json" "$out" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
line = json.loads(sys.argv[2])
assert m["format"] == "gda-agent-snapshot" and m["id"] == line["id"], (m, line)
r = m["retrain"]
assert r["phases"] == ["t"] and r["phases_learnt"] == ["t"] and r["parent_dir"] == "seed", r
assert r["dialogs"] > 0 and r["label_votes"] > 0 and "validation" in r and "parent_validation" in r, r
assert m["promotable"] is True, m
PY
if "$gda" retrain --data-dir "$tmp/d" --from t --base seed --out "$tmp/s1" >/dev/null 2>&1; then
  echo "retrain overwrote an existing snapshot"; exit 1
fi
if "$gda" retrain --data-dir "$tmp/d" --from nosuchphase --base seed --out "$tmp/s2" >/dev/null 2>"$tmp/err"; then
  echo "an unknown phase was accepted"; exit 1
fi
grep -q "no phase 'nosuchphase'" "$tmp/err" || { echo "unclear error: $(cat "$tmp/err")"; exit 1; }
# A child of s1 does not count s1's votes again.
out2=$("$gda" retrain --data-dir "$tmp/d" --from t --base "$tmp/s1" --out "$tmp/s3" --epochs 1 --validation-share 0 --json 2>/dev/null)
grep -q '"label_votes":0' <<<"$out2" || { echo "votes counted twice: $out2"; exit 1; }
"$gda" phase create p1 --shape paper --split test --condition trained="$tmp/s1" --data-dir "$tmp/d" >/dev/null
id=$(python3 -c "import json;print(json.load(open('$tmp/s1/manifest.json'))['id'])")
[ -f "$tmp/d/snapshots/$id/manifest.json" ] || { echo "snapshot not installed under the data dir"; exit 1; }
# The same snapshot marked not promotable (the flag lives in the manifest, outside the content id).
cp -r "$tmp/s1" "$tmp/bad"
python3 - "$tmp/bad/manifest.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1])); m["promotable"] = False
json.dump(m, open(sys.argv[1], "w"))
PY
if "$gda" phase create p2 --shape paper --split test --condition trained="$tmp/bad" --data-dir "$tmp/d" 2>"$tmp/err"; then
  echo "a snapshot marked not promotable was admitted"; exit 1
fi
grep -q "not promotable" "$tmp/err" || { echo "unclear refusal: $(cat "$tmp/err")"; exit 1; }
"$gda" phase create p2 --shape paper --split test --condition trained="$tmp/bad" --force --data-dir "$tmp/d" >/dev/null
echo ok
